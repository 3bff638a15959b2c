# Owned by the runtime work: the in-tree solver libraries of the committed
# generated/<name>/ folders, for tests and benchmarks:
#   tg_runtime_<name>   static library of one spec (trajgen_add_solver,
#                       cmake/TrajgenSolver.cmake), linking trajgen_runtime
#                       (the spec-independent runtime, built once)
#   tg_runtime_test     what tests/test_runtime_*.cpp link: ascent_n30
#   tg_ocp_runtime_ocp_n30  the optimal-control problem's spec-dependent
#                       runtime (runtime/ocp/, issue 11: its SCP subproblem so
#                       far) with generated/ocp_n30, for tests/test_ocp_scp.cpp;
#                       an OCP folder is never built as a geometric runtime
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

foreach(spec ocp_n30)
  if(TARGET trajgen_runtime AND EXISTS ${TG_GENERATED_ROOT}/${spec}/trajgen_ocp_solver.h)
    add_library(tg_ocp_runtime_${spec} STATIC ${CMAKE_CURRENT_SOURCE_DIR}/ocp/tg_ocp_scp.c ${CMAKE_CURRENT_SOURCE_DIR}/ocp/tg_ocp_solve.c
                ${TG_GENERATED_ROOT}/${spec}/tg_qp.c ${TG_GENERATED_ROOT}/${spec}/tg_ocp_layout.c)
    set_target_properties(tg_ocp_runtime_${spec} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(tg_ocp_runtime_${spec} PRIVATE ${TG_RUNTIME_WARNINGS})
    _trajgen_same_bits(tg_ocp_runtime_${spec})
    target_include_directories(tg_ocp_runtime_${spec} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ocp ${TG_GENERATED_ROOT}/${spec})
    target_link_libraries(tg_ocp_runtime_${spec} PUBLIC trajgen_runtime)
  endif()
endforeach()
