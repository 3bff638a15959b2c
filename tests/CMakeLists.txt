find_package(Catch2 2 REQUIRED)

add_library(trajgen_catch_main OBJECT catch_main.cpp)

# Control recovery (runtime C) on its own, for the verifier's tests of it;
# the verifier library itself never links runtime code.
if(EXISTS ${PROJECT_SOURCE_DIR}/runtime/tg_recover.c)
  add_library(tg_recover_lib STATIC ${PROJECT_SOURCE_DIR}/runtime/tg_recover.c ${PROJECT_SOURCE_DIR}/runtime/tg_math.c)
  target_include_directories(tg_recover_lib PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
  target_compile_options(tg_recover_lib PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(tg_recover_lib PUBLIC m)
endif()
target_link_libraries(trajgen_catch_main PUBLIC Catch2::Catch2)

# One executable per tests/test_<component>_*.cpp; the component prefix
# (qp, spec, model, ocp, verify, runtime, cli) decides what it links, so a test of
# one part builds without the others.
file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^test_([a-z]+)_" _ ${name})
  set(component ${CMAKE_MATCH_1})
  add_executable(${name} ${src} $<TARGET_OBJECTS:trajgen_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2)
  if(component STREQUAL "qp")
    target_link_libraries(${name} PRIVATE trajgen_qp)
  elseif(component STREQUAL "spec")
    target_link_libraries(${name} PRIVATE trajgen_spec)
  elseif(component STREQUAL "model")  # the generated folders of both problem families
    target_link_libraries(${name} PRIVATE trajgen_model trajgen_ocp)
  elseif(component STREQUAL "ocp")  # the generator's LGL grid and the runtime's OCP functions
    target_link_libraries(${name} PRIVATE trajgen_ocp)
    if(TARGET trajgen_runtime)
      target_link_libraries(${name} PRIVATE trajgen_runtime)
    endif()
    if(name STREQUAL "test_ocp_scp")  # the OCP's runtime with generated/ocp_n30
      target_link_libraries(${name} PRIVATE tg_ocp_runtime_ocp_n30)
    endif()
    if(name MATCHES "^test_ocp_solve")  # the OCP's loop, warm-started by the geometric ascent_n30
      target_link_libraries(${name} PRIVATE tg_ocp_runtime_ocp_n30 tg_runtime_test trajgen_spec trajgen_verify)
    endif()
  elseif(component STREQUAL "verify")
    target_link_libraries(${name} PRIVATE trajgen_verify)
    if(TARGET tg_recover_lib)
      target_link_libraries(${name} PRIVATE tg_recover_lib)
    endif()
  elseif(component STREQUAL "runtime")
    target_link_libraries(${name} PRIVATE trajgen_model trajgen_verify)
    if(TARGET tg_runtime_test)
      target_link_libraries(${name} PRIVATE tg_runtime_test)
    endif()
  else()
    target_link_libraries(${name} PRIVATE trajgen_cli)
    if(TARGET tg_recover_lib)  # test_cli_check_command builds trajectories with the verifier's helpers
      target_link_libraries(${name} PRIVATE tg_recover_lib)
    endif()
  endif()
  target_compile_definitions(${name} PRIVATE
    TRAJGEN_BINARY="$<TARGET_FILE:trajgen>"
    TRAJGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(component STREQUAL "cli")  # only they run the binary
    add_dependencies(${name} trajgen)
  endif()
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# Two specs in one program (issue 10): tests/link/two_specs.c built with the
# ascent_n10 solver, the ascent_n30 solver and both; tests/link/compare.cmake
# compares their answers and the libraries' symbols.
if(TARGET tg_runtime_ascent_n10 AND TARGET tg_runtime_ascent_n30)
  foreach(variant n10 n30 both)
    add_executable(tg_link_${variant} ${CMAKE_CURRENT_SOURCE_DIR}/link/two_specs.c)
    set_target_properties(tg_link_${variant} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(tg_link_${variant} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  endforeach()
  target_compile_definitions(tg_link_n10 PRIVATE TG_WITH_N10)
  target_link_libraries(tg_link_n10 PRIVATE tg_runtime_ascent_n10)
  target_compile_definitions(tg_link_n30 PRIVATE TG_WITH_N30)
  target_link_libraries(tg_link_n30 PRIVATE tg_runtime_ascent_n30)
  target_compile_definitions(tg_link_both PRIVATE TG_WITH_N10 TG_WITH_N30)
  target_link_libraries(tg_link_both PRIVATE tg_runtime_ascent_n10 tg_runtime_ascent_n30)
  # trajgen_add_solver(SPEC) in this build, OBJECT kind (tests/link/spec_rule.c).
  trajgen_add_solver(tg_solver_spec_n5 SPEC ${PROJECT_SOURCE_DIR}/problems/ascent_n5.json OBJECT)
  add_executable(tg_link_spec_rule ${CMAKE_CURRENT_SOURCE_DIR}/link/spec_rule.c)
  set_target_properties(tg_link_spec_rule PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(tg_link_spec_rule PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(tg_link_spec_rule PRIVATE tg_solver_spec_n5)
  add_test(NAME test_link_spec_rule COMMAND tg_link_spec_rule)
  # trajgen_add_solver(GENERATED) of an optimal-control folder (tests/link/ocp_rule.c).
  trajgen_add_solver(tg_solver_ocp_n30 GENERATED ${PROJECT_SOURCE_DIR}/generated/ocp_n30)
  add_executable(tg_link_ocp_rule ${CMAKE_CURRENT_SOURCE_DIR}/link/ocp_rule.c)
  set_target_properties(tg_link_ocp_rule PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(tg_link_ocp_rule PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(tg_link_ocp_rule PRIVATE tg_solver_ocp_n30)
  add_test(NAME test_link_ocp_rule COMMAND tg_link_ocp_rule)
  add_test(NAME test_link_two_specs
           COMMAND ${CMAKE_COMMAND} -DN10=$<TARGET_FILE:tg_link_n10> -DN30=$<TARGET_FILE:tg_link_n30>
                   -DBOTH=$<TARGET_FILE:tg_link_both> -DNM=${CMAKE_NM}
                   -DLIB_N10=$<TARGET_FILE:tg_runtime_ascent_n10> -DLIB_N30=$<TARGET_FILE:tg_runtime_ascent_n30>
                   -DCOMMON_LIB=$<TARGET_FILE:trajgen_runtime>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/link/compare.cmake)
endif()

# The CMake package (issue 10): install, relocate, build examples/flight_app
# against it from a clean folder, run it (tests/package/flight_app.cmake).
add_test(NAME test_package_flight_app
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_BINARY_DIR}/package_test "-DGENERATOR=${CMAKE_GENERATOR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/flight_app.cmake)
set_tests_properties(test_package_flight_app PROPERTIES TIMEOUT 300)

# Fuzz smoke (issue 7): tests/fuzz/run_smoke.sh builds the libFuzzer targets
# with clang in <build>/fuzz, replays tests/fuzz/findings/ and runs each
# target briefly with a fixed seed. Skipped (77) only without libFuzzer.
add_test(NAME fuzz_smoke COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run_smoke.sh ${CMAKE_BINARY_DIR}/fuzz
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(fuzz_smoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# Worst-case instruction counts (issue 12): the host numbers of
# generated/ascent_n5/tg_qp.h against a live callgrind measurement
# (tests/qp_wcet_callgrind.sh). Skipped (77) without valgrind.
add_test(NAME qp_wcet_callgrind COMMAND ${PROJECT_SOURCE_DIR}/tests/qp_wcet_callgrind.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(qp_wcet_callgrind PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# Same input, same bits (runtime/tg_math.h): the runtime's elementary
# functions built by gcc -O0 / -O2, gcc for an FMA CPU with -ffp-contract=off
# and clang for it (the file's pragma) print the same bits
# (tests/math_bits/compare_builds.sh; the FMA builds only on an FMA CPU).
add_test(NAME math_bits COMMAND ${PROJECT_SOURCE_DIR}/tests/math_bits/compare_builds.sh ${CMAKE_BINARY_DIR}/math_bits
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(math_bits PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# One trajectory solve on Cortex-M7 (issue 10, item 3): tests/m7/m7_solve.sh
# cross-compiles tests/m7/solve_driver.c with the runtime and the ascent_n10 and
# ascent_n30 solvers (-Os, -O2), runs it under qemu-system-arm (mps2-an500,
# semihosting) and compares with the host build. Skipped (77) without
# arm-none-eabi-gcc, newlib or qemu-system-arm.
add_test(NAME m7_solve COMMAND ${PROJECT_SOURCE_DIR}/tests/m7/m7_solve.sh ${CMAKE_BINARY_DIR}/m7_solve
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(m7_solve PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Python without building by hand (issue 10, item 5): python/trajgen.py loads
# the runtime `trajgen library` builds and solves the example scenario; the
# answer is compared with `trajgen solve` and checked by `trajgen check`
# (tests/test_python_wrapper.py, standard library only). Skipped (77) when
# there is no python3 on PATH.
add_test(NAME test_python_wrapper
         COMMAND sh -c "command -v python3 >/dev/null 2>&1 || { echo 'python3 not found: skipped'; exit 77; }; exec python3 \"$0\" \"$@\""
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_python_wrapper.py $<TARGET_FILE:trajgen> ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_python_wrapper PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
