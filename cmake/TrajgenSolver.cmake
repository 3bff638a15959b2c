# trajgen_add_solver(<target> SPEC <spec.json> [STATIC|OBJECT])
# trajgen_add_solver(<target> GENERATED <dir> [STATIC|OBJECT])
#
# A C99 library target holding one spec's trajectory solver: the spec's
# generated files (tg_qp.c, tg_layout.c) and the spec-dependent runtime
# source (runtime/tg_scp.c). For an optimal-control spec ("kind": "ocp_lgl",
# docs/ocp.md) the generated tg_qp.c, tg_ocp_layout.c and the OCP's
# spec-dependent runtime (runtime/ocp/: its subproblem and SCP loop); its
# callers include "tg_ocp_solve.h" (the folder and runtime/ocp are on the
# target's public include path, so one OCP spec per translation unit) and
# call <name>_ocp_solve_with, TG_OCP_WORKSPACE_BYTES being the workspace's
# size at compile time. Every symbol it defines is prefixed with the
# spec's "name" (<name>_solve_with, <name>_qp_solve, ...), so any number of
# specs link into one program. Its public include directory holds
# <name>/trajgen_solver.h (N, <NAME>_WORKSPACE_BYTES, the entry points); it
# links trajgen_runtime (alias trajgen::runtime), the spec-independent runtime
# (model, control recovery, segment clearance, status names: tg_*), a STATIC
# library made once per project from the same runtime sources, with libm
# where the platform has one.
#
# SPEC: `trajgen generate` runs at build time, again whenever the spec file
# (or the trajgen tool) changes; the output goes to
# ${CMAKE_CURRENT_BINARY_DIR}/<target>_trajgen/<name>/. GENERATED: an existing
# folder written by `trajgen generate` (the committed generated/<name>/ of the
# trajgen sources). STATIC is the default. No warning or optimisation flags
# are set: the targets build with the project's own flags (C99 is required;
# CMAKE_POSITION_INDEPENDENT_CODE to put them in a shared library). The target
# properties TRAJGEN_SPEC_NAME and TRAJGEN_GENERATED_DIR give the spec's name
# and the folder of its generated files.
#
# Found by find_package(trajgen CONFIG) (trajgenConfig.cmake) or by
# add_subdirectory(<trajgen sources>) (the top-level CMakeLists.txt); both
# record where the runtime is and which trajgen to run as global properties.
# TRAJGEN_EXECUTABLE, if set, names another trajgen to run (e.g. a host build
# when cross-compiling).
include_guard(GLOBAL)

# The runtime's sources: those that include a spec's generated headers are
# compiled per spec, the others once.
function(_trajgen_runtime_sources spec_out common_out)
  get_property(dir GLOBAL PROPERTY TRAJGEN_RUNTIME_SOURCE_DIR)
  file(GLOB all CONFIGURE_DEPENDS ${dir}/*.c)
  list(SORT all)
  set(spec "")
  set(common "")
  foreach(f IN LISTS all)
    file(STRINGS ${f} hits REGEX "^[ \t]*#[ \t]*include[ \t]*\"tg_(names|layout|qp)\\.h\"")
    if(hits)
      list(APPEND spec ${f})
    else()
      list(APPEND common ${f})
    endif()
  endforeach()
  if(NOT spec OR NOT common)
    message(FATAL_ERROR "trajgen: no runtime sources in '${dir}'")
  endif()
  set(${spec_out} ${spec} PARENT_SCOPE)
  set(${common_out} ${common} PARENT_SCOPE)
endfunction()

# Not a warning flag but part of the results: a multiply-add fused into one
# instruction rounds once instead of twice, so with contraction (GCC's default
# outside ISO mode, Clang's within expressions) the flight build and the host
# would give different bits (runtime/tg_math.h).
function(_trajgen_same_bits target)
  target_compile_options(${target} PRIVATE $<$<C_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
endfunction()

# trajgen_runtime: the spec-independent part, once per project.
function(_trajgen_common_runtime)
  if(TARGET trajgen_runtime)
    return()
  endif()
  _trajgen_runtime_sources(spec_sources common_sources)
  get_property(include_dir GLOBAL PROPERTY TRAJGEN_RUNTIME_INCLUDE_DIR)
  add_library(trajgen_runtime STATIC ${common_sources})
  add_library(trajgen::runtime ALIAS trajgen_runtime)
  set_target_properties(trajgen_runtime PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_include_directories(trajgen_runtime PUBLIC ${include_dir})
  _trajgen_same_bits(trajgen_runtime)
  # libm where the platform has a separate one (glibc, musl, newlib, BSDs);
  # none on Windows, where the C library has the maths.
  find_library(TRAJGEN_LIBM m)
  mark_as_advanced(TRAJGEN_LIBM)
  if(TRAJGEN_LIBM)
    target_link_libraries(trajgen_runtime PUBLIC m)
  endif()
endfunction()

function(trajgen_add_solver target)
  cmake_parse_arguments(PARSE_ARGV 1 TG "STATIC;OBJECT" "SPEC;GENERATED" "")
  if(TG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "trajgen_add_solver(${target}): unknown arguments: ${TG_UNPARSED_ARGUMENTS}")
  endif()
  if(TG_STATIC AND TG_OBJECT)
    message(FATAL_ERROR "trajgen_add_solver(${target}): STATIC or OBJECT, not both")
  endif()
  if((TG_SPEC AND TG_GENERATED) OR (NOT TG_SPEC AND NOT TG_GENERATED))
    message(FATAL_ERROR "trajgen_add_solver(${target}): give SPEC <spec.json> or GENERATED <dir>")
  endif()
  set(kind STATIC)
  if(TG_OBJECT)
    set(kind OBJECT)
  endif()

  if(TG_SPEC)
    get_filename_component(spec ${TG_SPEC} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    if(NOT EXISTS ${spec})
      message(FATAL_ERROR "trajgen_add_solver(${target}): spec '${spec}' not found")
    endif()
    # The name decides the folder and the C prefix: read it now, and read
    # it again (reconfigure) when the spec changes.
    file(READ ${spec} json)
    string(JSON name ERROR_VARIABLE json_error GET "${json}" name)
    if(json_error)
      message(FATAL_ERROR "trajgen_add_solver(${target}): ${spec}: no \"name\" (${json_error})")
    endif()
    # An optimal-control spec generates a folder of another kind (docs/ocp.md).
    string(JSON spec_kind ERROR_VARIABLE kind_error GET "${json}" kind)
    set(ocp FALSE)
    if(NOT kind_error AND spec_kind STREQUAL "ocp_lgl")
      set(ocp TRUE)
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${spec})
    if(DEFINED TRAJGEN_EXECUTABLE)
      set(tool ${TRAJGEN_EXECUTABLE})
      set(tool_file ${TRAJGEN_EXECUTABLE})
    else()
      get_property(tool GLOBAL PROPERTY TRAJGEN_GENERATOR)
      set(tool_file $<TARGET_FILE:${tool}>)
    endif()
    set(root ${CMAKE_CURRENT_BINARY_DIR}/${target}_trajgen)
    set(gen ${root}/${name})
    file(MAKE_DIRECTORY ${root})
    if(ocp)
      set(gen_sources ${gen}/tg_qp.c ${gen}/tg_ocp_layout.c)
      set(gen_headers ${gen}/tg_qp.h ${gen}/tg_ocp_layout.h ${gen}/tg_names.h ${gen}/trajgen_ocp_solver.h)
    else()
      set(gen_sources ${gen}/tg_qp.c ${gen}/tg_layout.c)
      set(gen_headers ${gen}/tg_qp.h ${gen}/tg_layout.h ${gen}/tg_names.h ${gen}/trajgen_solver.h)
    endif()
    add_custom_command(
      OUTPUT ${gen_sources} ${gen_headers} ${gen}/report.json
      COMMAND ${tool} generate ${spec} -o ${gen}
      DEPENDS ${spec} ${tool_file}
      COMMENT "trajgen: generating the solver of spec ${name}"
      VERBATIM)
  else()
    get_filename_component(gen ${TG_GENERATED} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    set(ocp FALSE)
    if(EXISTS ${gen}/trajgen_ocp_solver.h)
      set(ocp TRUE)
    endif()
    if(NOT EXISTS ${gen}/report.json OR (NOT ocp AND NOT EXISTS ${gen}/trajgen_solver.h))
      message(FATAL_ERROR "trajgen_add_solver(${target}): '${gen}' is not a folder written by trajgen generate")
    endif()
    file(READ ${gen}/report.json json)
    string(JSON name GET "${json}" name)
    get_filename_component(root ${gen} DIRECTORY)
    file(GLOB gen_sources CONFIGURE_DEPENDS ${gen}/*.c)
  endif()

  _trajgen_common_runtime()
  if(ocp)
    get_property(runtime_dir GLOBAL PROPERTY TRAJGEN_RUNTIME_SOURCE_DIR)
    file(GLOB spec_sources CONFIGURE_DEPENDS ${runtime_dir}/ocp/*.c)
    list(SORT spec_sources)
    if(NOT spec_sources)
      message(FATAL_ERROR "trajgen: no optimal-control runtime sources in '${runtime_dir}/ocp'")
    endif()
  else()
    _trajgen_runtime_sources(spec_sources common_sources)
  endif()
  add_library(${target} ${kind} ${spec_sources} ${gen_sources})
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                        TRAJGEN_SPEC_NAME ${name} TRAJGEN_GENERATED_DIR ${gen})
  if(ocp)
    # tg_ocp_solve.h (runtime/ocp) reads the folder's tg_names.h and tg_qp.h.
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}> $<BUILD_INTERFACE:${gen}>
                               $<BUILD_INTERFACE:${runtime_dir}/ocp>)
  else()
    # <name>/trajgen_solver.h for users; the folder itself (tg_layout.h, ...)
    # only for the library's own sources.
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}> PRIVATE ${gen})
  endif()
  target_link_libraries(${target} PUBLIC trajgen_runtime)
  _trajgen_same_bits(${target})
endfunction()
