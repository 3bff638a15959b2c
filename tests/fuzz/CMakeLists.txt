# libFuzzer harnesses (issue 7). A project of its own, configured with clang:
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz -j2
# The main build uses gcc; tests/fuzz/run_smoke.sh does the above in a
# sub-build folder and runs every target briefly with a fixed seed.
cmake_minimum_required(VERSION 3.25)
project(trajgen_fuzz LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

get_filename_component(TG_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(TG_FUZZ_SPEC ascent_n10 CACHE STRING "generated/<spec> the runtime harness is compiled with")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Every object is instrumented (coverage + ASan + UBSan); UB aborts instead
# of printing and going on, so libFuzzer keeps the input. Float division by
# zero is not in "undefined" (the runtime may divide to Inf on purpose).
set(TG_SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
add_compile_options(${TG_SAN} -fsanitize=fuzzer-no-link -O1)
add_link_options(${TG_SAN})

# Host code under test: the readers (spec/, qp/ readers) and the verifier.
file(GLOB spec_srcs ${TG_ROOT}/generator/spec/*.cpp)
# The verifier without its report / SVG / command parts.
set(verify_srcs ${TG_ROOT}/generator/verify/verifier.cpp ${TG_ROOT}/generator/verify/kinematics.cpp
                ${TG_ROOT}/generator/verify/flight_model.cpp ${TG_ROOT}/generator/verify/rk45.cpp
                ${TG_ROOT}/generator/verify/path_clearance.cpp ${TG_ROOT}/generator/verify/check_ledger.cpp
                ${TG_ROOT}/generator/verify/flown_path.cpp ${TG_ROOT}/generator/verify/point_clearance.cpp)
set(qp_srcs ${TG_ROOT}/generator/qp/qp_json.cpp ${TG_ROOT}/generator/qp/qps_reader.cpp
            ${TG_ROOT}/generator/qp/kkt_structure.cpp ${TG_ROOT}/generator/qp/csc_builder.cpp)
add_library(fuzz_host STATIC ${spec_srcs} ${verify_srcs} ${qp_srcs})
target_include_directories(fuzz_host PUBLIC ${TG_ROOT}/generator ${TG_ROOT}/runtime)
target_compile_definitions(fuzz_host PUBLIC TRAJGEN_SOURCE_DIR="${TG_ROOT}")
# spec/obstacle.cpp converts with the runtime's sin, cos and log (runtime/tg_math.h);
# a library of its own, out of reach of the C++ precompiled header
add_library(fuzz_host_math STATIC ${TG_ROOT}/runtime/tg_math.c)
target_link_libraries(fuzz_host PUBLIC fuzz_host_math Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
# nlohmann/json and fmt dominate the build: one precompiled header for the
# host sources (a unity build would break on the sources'
# file-local constants of the same name).
target_precompile_headers(fuzz_host PRIVATE <nlohmann/json.hpp> <fmt/format.h> <string> <vector> <array>)

# The C runtime with one spec's generated solver. The runtime is
# instrumented like the rest; the generated QP solver (fixed-pattern loops,
# no branches worth steering to) gets -O2 and the sanitizers without coverage
# instrumentation: instrumented at -O1 a solve took seconds, not milliseconds.
file(GLOB rt_srcs ${TG_ROOT}/runtime/*.c)
file(GLOB gen_srcs ${TG_ROOT}/generated/${TG_FUZZ_SPEC}/*.c)
set_source_files_properties(${gen_srcs} PROPERTIES COMPILE_OPTIONS "-fno-sanitize-coverage=trace-pc-guard,trace-cmp,indirect-calls,pc-table,inline-8bit-counters;-O2")
set_source_files_properties(${rt_srcs} PROPERTIES COMPILE_OPTIONS "-O2")
add_library(fuzz_runtime_c STATIC ${rt_srcs} ${gen_srcs})
target_include_directories(fuzz_runtime_c PUBLIC ${TG_ROOT}/runtime ${TG_ROOT}/generated/${TG_FUZZ_SPEC})
target_link_libraries(fuzz_runtime_c PUBLIC m)
set_target_properties(fuzz_runtime_c PROPERTIES C_EXTENSIONS OFF)  # as runtime/CMakeLists.txt

foreach(t spec scenario trajectory qp_json qps runtime)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_compile_options(fuzz_${t} PRIVATE -Wall -Wextra)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${t} PRIVATE fuzz_host)
  target_compile_definitions(fuzz_${t} PRIVATE TG_FUZZ_SPEC_PATH="${TG_ROOT}/problems/${TG_FUZZ_SPEC}.json")
endforeach()
target_link_libraries(fuzz_runtime PRIVATE fuzz_runtime_c)
