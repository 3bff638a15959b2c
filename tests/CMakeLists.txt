find_package(Catch2 2 REQUIRED)

add_library(trajgen_catch_main OBJECT catch_main.cpp)

# Control recovery (runtime C) on its own, for the verifier's tests of it;
# the verifier library itself never links runtime code.
if(EXISTS ${PROJECT_SOURCE_DIR}/runtime/tg_recover.c)
  add_library(tg_recover_lib STATIC ${PROJECT_SOURCE_DIR}/runtime/tg_recover.c)
  target_include_directories(tg_recover_lib PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
  target_compile_options(tg_recover_lib PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(tg_recover_lib PUBLIC m)
endif()
target_link_libraries(trajgen_catch_main PUBLIC Catch2::Catch2)

# One executable per tests/test_<component>_*.cpp; the component prefix
# (qp, spec, model, verify, runtime, cli) decides what it links, so a test of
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
  elseif(component STREQUAL "model")
    target_link_libraries(${name} PRIVATE trajgen_model)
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
  endif()
  target_compile_definitions(${name} PRIVATE
    TRAJGEN_BINARY="$<TARGET_FILE:trajgen>"
    TRAJGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(component STREQUAL "cli")  # only they run the binary
    add_dependencies(${name} trajgen)
  endif()
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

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
