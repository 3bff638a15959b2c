# Owned by the runtime work: the in-tree solver libraries of the committed
# generated/<name>/ folders, for tests and benchmarks:
#   tg_runtime_<name>   static library of one spec (trajgen_add_solver,
#                       cmake/TrajgenSolver.cmake), linking trajgen_runtime
#                       (the spec-independent runtime, built once)
#   tg_runtime_test     what tests/test_runtime_*.cpp link: ascent_n30
# Here, unlike for users of the package, the runtime's own sources build
# with -Wall -Wextra -Wpedantic -Werror, and the generated folder is on the
# include path of the tests (tg_layout.h, tg_qp.h, tg_names.h).
# A project that add_subdirectory()s trajgen gets none of this: its
# trajgen_add_solver() calls make trajgen_runtime with its own flags.
if(NOT PROJECT_IS_TOP_LEVEL AND NOT TRAJGEN_BUILD_TESTS AND NOT TRAJGEN_BUILD_BENCH)
  return()
endif()
set(TG_RUNTIME_WARNINGS -Wall -Wextra -Wpedantic -Werror)

set(TG_GENERATED_ROOT ${PROJECT_SOURCE_DIR}/generated)
foreach(spec ascent_n5 ascent_n10 ascent_n15 ascent_n20 ascent_n30)
  if(EXISTS ${TG_GENERATED_ROOT}/${spec}/trajgen_solver.h)
    trajgen_add_solver(tg_runtime_${spec} GENERATED ${TG_GENERATED_ROOT}/${spec} STATIC)
    target_compile_options(tg_runtime_${spec} PRIVATE ${TG_RUNTIME_WARNINGS})
    target_include_directories(tg_runtime_${spec} PUBLIC ${TG_GENERATED_ROOT}/${spec})
  endif()
endforeach()
if(TARGET trajgen_runtime)
  target_compile_options(trajgen_runtime PRIVATE ${TG_RUNTIME_WARNINGS})
endif()

if(TARGET tg_runtime_ascent_n30)
  add_library(tg_runtime_test ALIAS tg_runtime_ascent_n30)
endif()
