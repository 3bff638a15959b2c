cmake_minimum_required(VERSION 3.25)
project(trajgen VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The host tool is split into one static library per folder of generator/,
# so that data flows one way: spec -> model -> qp (structure, emission) and
# scenario -> verify; host/ runs the compiled runtime; cli/ holds the
# commands, on top of all of them.
function(trajgen_component name)
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generator/${name}/*.cpp)
  if(srcs)
    add_library(trajgen_${name} STATIC ${srcs})
    target_compile_options(trajgen_${name} PRIVATE -Wall -Wextra)
    set(scope PUBLIC)
  else()  # headers only (so far)
    add_library(trajgen_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(trajgen_${name} ${scope} ${PROJECT_SOURCE_DIR}/generator)
  target_compile_definitions(trajgen_${name} ${scope}
    TRAJGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(trajgen_${name} ${scope} ${ARGN}
    Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
endfunction()

# common/: what every part shares (InputError), headers only.
trajgen_component(common)
trajgen_component(qp trajgen_common)
# The flags the tool compiles emitted C with unless $TRAJGEN_CFLAGS says
# otherwise (generator/qp/c_compiler.hpp: `solve`, `bench`, `qp`, `bench-qp`).
set(TRAJGEN_DEFAULT_CFLAGS "-O2" CACHE STRING "C flags trajgen compiles emitted code with by default")
set_property(SOURCE ${PROJECT_SOURCE_DIR}/generator/qp/c_compiler.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS "TRAJGEN_DEFAULT_CFLAGS=\"${TRAJGEN_DEFAULT_CFLAGS}\"")
# The templates and runtime sources, embedded in the tool (cmake/embed_files.cmake,
# generator/qp/embedded_files.hpp): an installed trajgen needs no source tree.
file(GLOB trajgen_embedded CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*.in
     ${PROJECT_SOURCE_DIR}/runtime/*.c ${PROJECT_SOURCE_DIR}/runtime/*.h
     ${PROJECT_SOURCE_DIR}/runtime/ocp/*.c ${PROJECT_SOURCE_DIR}/runtime/ocp/*.h)
list(SORT trajgen_embedded)
list(JOIN trajgen_embedded "\n" trajgen_embedded_lines)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/embedded_files.txt CONTENT "${trajgen_embedded_lines}\n")
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/embedded_files.cpp
  COMMAND ${CMAKE_COMMAND} -DLIST=${PROJECT_BINARY_DIR}/embedded_files.txt -DBASE=${PROJECT_SOURCE_DIR}
          -DOUT=${PROJECT_BINARY_DIR}/embedded_files.cpp -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${trajgen_embedded} ${PROJECT_BINARY_DIR}/embedded_files.txt ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding templates/ and runtime/ in trajgen" VERBATIM)
target_sources(trajgen_qp PRIVATE ${PROJECT_BINARY_DIR}/embedded_files.cpp)
trajgen_component(spec trajgen_common)
# The runtime's elementary functions (runtime/tg_math.c), so that the host's
# speed/heading -> velocity and standoff -> level conversions are the
# runtime's to the bit, on every platform.
target_sources(trajgen_spec PRIVATE ${PROJECT_SOURCE_DIR}/runtime/tg_math.c)
target_include_directories(trajgen_spec PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
# emit/: what every generated folder shares, whatever the problem family
# (the QP solver's options, tg_names.h, position tables, report.json).
trajgen_component(emit trajgen_spec trajgen_qp)
trajgen_component(model trajgen_spec trajgen_qp trajgen_emit)
# the flown check's loop bound (runtime/tg_flown_path.h) for its WCET term
target_include_directories(trajgen_model PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
# ocp/: the pseudospectral optimal-control problem of problem.md Sec. 4
# (LGL collocation; docs/ocp.md), the generator's second problem family.
trajgen_component(ocp trajgen_spec trajgen_qp trajgen_emit)
trajgen_component(verify trajgen_spec trajgen_ocp)  # ocp: the LGL grid the OCP check uses

# host/: the compiled runtime in the host (RuntimeLibrary: generate, compile,
# cache, load; the C ABI conversion; solve_scenario; QP dumps), for the
# commands, the benchmarks and the tests.
trajgen_component(host trajgen_model trajgen_ocp ${CMAKE_DL_LIBS})
target_include_directories(trajgen_host PUBLIC ${PROJECT_SOURCE_DIR}/runtime)

# The command line: every command (cli/*_command.cpp) and its options;
# everything but main() is a library, so that benchmarks can drive the same
# solve path as `trajgen solve`.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generator/cli/*.cpp)
list(REMOVE_ITEM cli_srcs ${PROJECT_SOURCE_DIR}/generator/cli/main.cpp)
add_library(trajgen_cli STATIC ${cli_srcs})
target_link_libraries(trajgen_cli PUBLIC trajgen_host trajgen_verify trajgen_ocp)
target_compile_options(trajgen_cli PRIVATE -Wall -Wextra)
add_executable(trajgen ${PROJECT_SOURCE_DIR}/generator/cli/main.cpp)
target_link_libraries(trajgen PRIVATE trajgen_cli)
target_compile_options(trajgen PRIVATE -Wall -Wextra)

# trajgen_add_solver() (cmake/TrajgenSolver.cmake) for this build and for a
# project that adds these sources with add_subdirectory(): the runtime of this
# tree, this build's trajgen.
set_property(GLOBAL PROPERTY TRAJGEN_RUNTIME_SOURCE_DIR ${PROJECT_SOURCE_DIR}/runtime)
set_property(GLOBAL PROPERTY TRAJGEN_RUNTIME_INCLUDE_DIR ${PROJECT_SOURCE_DIR}/runtime)
set_property(GLOBAL PROPERTY TRAJGEN_GENERATOR trajgen)
include(${PROJECT_SOURCE_DIR}/cmake/TrajgenSolver.cmake)

add_subdirectory(runtime)

option(TRAJGEN_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
if(TRAJGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(TRAJGEN_BUILD_BENCH "Build the benchmarks" OFF)
if(TRAJGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installation (issue 10): the tool (templates and runtime embedded), the
# runtime's headers and sources, and the CMake package trajgenConfig.cmake
# with trajgen_add_solver(). Relocatable.
option(TRAJGEN_INSTALL "Install rules for trajgen (off when added with add_subdirectory)" ${PROJECT_IS_TOP_LEVEL})
if(TRAJGEN_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(TRAJGEN_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/trajgen)
  set(TRAJGEN_INSTALL_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/trajgen)
  set(TRAJGEN_INSTALL_RUNTIME_DIR ${CMAKE_INSTALL_DATADIR}/trajgen/runtime)
  install(TARGETS trajgen EXPORT trajgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  file(GLOB trajgen_runtime_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/*.h)
  file(GLOB trajgen_runtime_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/*.c)
  install(FILES ${trajgen_runtime_headers} DESTINATION ${TRAJGEN_INSTALL_INCLUDE_DIR})
  install(FILES ${trajgen_runtime_sources} DESTINATION ${TRAJGEN_INSTALL_RUNTIME_DIR})
  # The optimal-control runtime (compiled per OCP spec by trajgen_add_solver).
  file(GLOB trajgen_ocp_runtime CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/ocp/*.c ${PROJECT_SOURCE_DIR}/runtime/ocp/*.h)
  install(FILES ${trajgen_ocp_runtime} DESTINATION ${TRAJGEN_INSTALL_RUNTIME_DIR}/ocp)
  install(EXPORT trajgenTargets NAMESPACE trajgen:: DESTINATION ${TRAJGEN_INSTALL_CMAKE_DIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/trajgenConfig.cmake.in
    ${PROJECT_BINARY_DIR}/trajgenConfig.cmake INSTALL_DESTINATION ${TRAJGEN_INSTALL_CMAKE_DIR}
    PATH_VARS TRAJGEN_INSTALL_INCLUDE_DIR TRAJGEN_INSTALL_RUNTIME_DIR)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/trajgenConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/trajgenConfig.cmake ${PROJECT_BINARY_DIR}/trajgenConfigVersion.cmake
    ${PROJECT_SOURCE_DIR}/cmake/TrajgenSolver.cmake DESTINATION ${TRAJGEN_INSTALL_CMAKE_DIR})
endif()
