# Owned by the runtime work: defines tg_runtime_test (runtime + one spec's
# generated files, for tests) and the per-spec shared objects for `trajgen solve`.
#
# trajgen_add_runtime(<name> <generated dir>) builds, from the runtime sources
# and the C files of one generated/<name>/ folder:
#   tg_runtime_<name>         static library (flight code)
#   tg_runtime_<name>_shared  shared object, -fPIC (what `trajgen solve` loads)
# Flight-code users can call it from their own CMake for any target.
set(TG_RUNTIME_DIR ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB TG_RUNTIME_SOURCES CONFIGURE_DEPENDS ${TG_RUNTIME_DIR}/*.c)
set(TG_RUNTIME_WARNINGS -Wall -Wextra -Wpedantic -Werror)

function(trajgen_add_runtime name gen_dir)
  file(GLOB gen_sources CONFIGURE_DEPENDS ${gen_dir}/*.c)
  foreach(kind static shared)
    if(kind STREQUAL "static")
      set(target tg_runtime_${name})
      add_library(${target} STATIC ${TG_RUNTIME_SOURCES} ${gen_sources})
    else()
      set(target tg_runtime_${name}_shared)
      add_library(${target} SHARED ${TG_RUNTIME_SOURCES} ${gen_sources})
      set_target_properties(${target} PROPERTIES OUTPUT_NAME tg_runtime_${name})
    endif()
    set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                          C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
    target_include_directories(${target} PUBLIC ${TG_RUNTIME_DIR} ${gen_dir})
    target_compile_options(${target} PRIVATE ${TG_RUNTIME_WARNINGS})
    target_link_libraries(${target} PUBLIC m)
  endforeach()
endfunction()

set(TG_GENERATED_ROOT ${PROJECT_SOURCE_DIR}/generated)
foreach(spec ascent_n5 ascent_n10 ascent_n15 ascent_n20 ascent_n30)
  if(EXISTS ${TG_GENERATED_ROOT}/${spec}/tg_layout.c AND EXISTS ${TG_GENERATED_ROOT}/${spec}/tg_qp.c)
    trajgen_add_runtime(${spec} ${TG_GENERATED_ROOT}/${spec})
  endif()
endforeach()

# What tests/test_runtime_*.cpp link: the default spec, N = 30.
if(TARGET tg_runtime_ascent_n30)
  add_library(tg_runtime_test ALIAS tg_runtime_ascent_n30)
endif()
