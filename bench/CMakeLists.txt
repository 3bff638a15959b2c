# Benchmarks (top level: -DTRAJGEN_BUILD_BENCH=ON). The Ipopt peer solver and
# the comparison are built only when pkg-config finds ipopt; the Google
# Benchmark micro benchmarks only when find_package(benchmark) succeeds.

# Control recovery (runtime C) for the Ipopt side's trajectories.
add_library(trajgen_bench_recover STATIC ${PROJECT_SOURCE_DIR}/runtime/tg_recover.c ${PROJECT_SOURCE_DIR}/runtime/tg_math.c)
target_include_directories(trajgen_bench_recover PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
set_target_properties(trajgen_bench_recover PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(trajgen_bench_recover PUBLIC m)

# The OCP's runtime model for the Ipopt peer on the collocated OCP (dynamics,
# defects, Eq. 3 by LGL quadrature, node clearance and control rows, the
# starts): the runtime's own sources, with the runtime's -ffp-contract=off.
add_library(trajgen_bench_ocp_model STATIC
  ${PROJECT_SOURCE_DIR}/runtime/tg_ocp_model.c ${PROJECT_SOURCE_DIR}/runtime/tg_ocp_start.c
  ${PROJECT_SOURCE_DIR}/runtime/tg_pchip.c ${PROJECT_SOURCE_DIR}/runtime/tg_model.c
  ${PROJECT_SOURCE_DIR}/runtime/tg_segment_clearance.c)
set_target_properties(trajgen_bench_ocp_model PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(trajgen_bench_ocp_model PRIVATE $<$<C_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
target_link_libraries(trajgen_bench_ocp_model PUBLIC trajgen_bench_recover)

# The Monte Carlo scenarios of `trajgen bench` as files (no Ipopt needed).
add_executable(trajgen_scenarios ${CMAKE_CURRENT_SOURCE_DIR}/write_scenarios.cpp)
target_link_libraries(trajgen_scenarios PRIVATE trajgen_spec)
target_compile_options(trajgen_scenarios PRIVATE -Wall -Wextra)

# The summariser of bench/ocp_compare/run.sh on a made-up run (Python 3, standard library).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET trajgen_catch_main)
  add_test(NAME test_ocp_compare_summarise
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ocp_compare/test_summarise.py)
endif()

# Pictures and the Eq. 3 cost (no Ipopt needed).
add_library(trajgen_bench_report STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/report/eq3_cost.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report/svg_chart.cpp)
target_include_directories(trajgen_bench_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajgen_bench_report PUBLIC trajgen_spec)
target_compile_options(trajgen_bench_report PRIVATE -Wall -Wextra)

find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
endif()

if(IPOPT_FOUND)
  file(GLOB ipopt_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ipopt/*.cpp)
  add_library(trajgen_ipopt STATIC ${ipopt_srcs})
  target_include_directories(trajgen_ipopt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  find_package(Threads REQUIRED)
  target_link_libraries(trajgen_ipopt PUBLIC PkgConfig::IPOPT trajgen_verify trajgen_ocp trajgen_bench_ocp_model
                        trajgen_bench_recover Threads::Threads)
  target_compile_options(trajgen_ipopt PRIVATE -Wall -Wextra)

  # Ipopt on the LGL-collocated OCP, the peer of trajgen's OCP solver (issue 11).
  add_executable(trajgen_ocp_ipopt ${CMAKE_CURRENT_SOURCE_DIR}/ocp_ipopt.cpp)
  target_link_libraries(trajgen_ocp_ipopt PRIVATE trajgen_ipopt trajgen_bench_report)
  target_compile_options(trajgen_ocp_ipopt PRIVATE -Wall -Wextra)

  add_executable(trajgen_compare ${CMAKE_CURRENT_SOURCE_DIR}/compare_ipopt.cpp)
  target_link_libraries(trajgen_compare PRIVATE trajgen_ipopt trajgen_cli trajgen_bench_report)
  target_compile_options(trajgen_compare PRIVATE -Wall -Wextra)

  if(TARGET trajgen_catch_main)
    find_package(Catch2 2 REQUIRED)
    add_executable(test_cli_ipopt_derivatives ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_ipopt_derivatives.cpp
                   $<TARGET_OBJECTS:trajgen_catch_main>)
    target_link_libraries(test_cli_ipopt_derivatives PRIVATE trajgen_ipopt Catch2::Catch2)
    target_compile_definitions(test_cli_ipopt_derivatives PRIVATE TRAJGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME test_cli_ipopt_derivatives COMMAND test_cli_ipopt_derivatives
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    add_executable(test_cli_ipopt_report ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_ipopt_report.cpp
                   $<TARGET_OBJECTS:trajgen_catch_main>)
    target_link_libraries(test_cli_ipopt_report PRIVATE trajgen_ipopt trajgen_bench_report Catch2::Catch2)
    target_compile_definitions(test_cli_ipopt_report PRIVATE TRAJGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME test_cli_ipopt_report COMMAND test_cli_ipopt_report
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    add_executable(test_cli_ipopt_ocp ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_ipopt_ocp.cpp
                   $<TARGET_OBJECTS:trajgen_catch_main>)
    target_link_libraries(test_cli_ipopt_ocp PRIVATE trajgen_ipopt Catch2::Catch2)
    target_compile_definitions(test_cli_ipopt_ocp PRIVATE TRAJGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME test_cli_ipopt_ocp COMMAND test_cli_ipopt_ocp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    add_executable(test_cli_ocp_ipopt_tool ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_ocp_ipopt_tool.cpp
                   $<TARGET_OBJECTS:trajgen_catch_main>)
    target_link_libraries(test_cli_ocp_ipopt_tool PRIVATE trajgen_spec Catch2::Catch2)
    target_compile_definitions(test_cli_ocp_ipopt_tool PRIVATE TRAJGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               TRAJGEN_OCP_IPOPT_BINARY="$<TARGET_FILE:trajgen_ocp_ipopt>"
                               TRAJGEN_SCENARIOS_BINARY="$<TARGET_FILE:trajgen_scenarios>")
    add_dependencies(test_cli_ocp_ipopt_tool trajgen_ocp_ipopt trajgen_scenarios)
    add_test(NAME test_cli_ocp_ipopt_tool COMMAND test_cli_ocp_ipopt_tool WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    add_executable(test_cli_ipopt_compare ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_ipopt_compare.cpp
                   $<TARGET_OBJECTS:trajgen_catch_main>)
    target_link_libraries(test_cli_ipopt_compare PRIVATE Catch2::Catch2 nlohmann_json::nlohmann_json)
    target_compile_definitions(test_cli_ipopt_compare PRIVATE TRAJGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               TRAJGEN_COMPARE_BINARY="$<TARGET_FILE:trajgen_compare>")
    add_dependencies(test_cli_ipopt_compare trajgen_compare)
    add_test(NAME test_cli_ipopt_compare COMMAND test_cli_ipopt_compare
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
else()
  message(STATUS "bench: ipopt not found by pkg-config, skipping the Ipopt comparison")
endif()

# One micro-benchmark executable per spec whose static runtime exists: the
# emitted tg_qp.h differs per spec, so one program can hold only one.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  foreach(spec ascent_n5 ascent_n10 ascent_n15 ascent_n20 ascent_n30)
    if(TARGET tg_runtime_${spec})
      set(target trajgen_micro_bench_${spec})
      add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/micro_bench.cpp)
      target_link_libraries(${target} PRIVATE tg_runtime_${spec} trajgen_spec benchmark::benchmark)
      target_compile_definitions(${target} PRIVATE
        TRAJGEN_MICRO_SPEC="${PROJECT_SOURCE_DIR}/problems/${spec}.json")
      if(IPOPT_FOUND)
        target_link_libraries(${target} PRIVATE trajgen_ipopt)
        target_compile_definitions(${target} PRIVATE TRAJGEN_HAVE_IPOPT=1)
      endif()
      target_compile_options(${target} PRIVATE -Wall -Wextra)
      list(APPEND micro_targets ${target})
    endif()
  endforeach()
  if(micro_targets)
    add_custom_target(trajgen_micro_bench DEPENDS ${micro_targets})
  endif()
else()
  message(STATUS "bench: Google Benchmark not found, skipping the micro benchmarks")
endif()

# Same bits out: every result bit of the emitted solver on fixed QP sets, to
# diff two versions of the emitter (docs/qp_solver.md, "Memory").
add_executable(trajgen_qp_bits ${CMAKE_CURRENT_SOURCE_DIR}/qp_bits.cpp)
target_link_libraries(trajgen_qp_bits PRIVATE trajgen_qp)
target_compile_options(trajgen_qp_bits PRIVATE -Wall -Wextra)

# The KKT forms of the OCP's SCP subproblem (issue 11; docs/ocp.md).
add_executable(trajgen_ocp_structure ${CMAKE_CURRENT_SOURCE_DIR}/ocp_structure.cpp)
target_link_libraries(trajgen_ocp_structure PRIVATE trajgen_ocp trajgen_qp)
target_compile_options(trajgen_ocp_structure PRIVATE -Wall -Wextra)
