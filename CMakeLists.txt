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
# scenario -> verify. cli/ holds the command-line front end only.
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

trajgen_component(qp)
trajgen_component(spec)
trajgen_component(model trajgen_spec trajgen_qp)
trajgen_component(verify trajgen_spec)

# The command line: everything but main() is a library, so that benchmarks
# can drive the same solve path as `trajgen solve`.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generator/cli/*.cpp)
list(REMOVE_ITEM cli_srcs ${PROJECT_SOURCE_DIR}/generator/cli/main.cpp)
add_library(trajgen_cli STATIC ${cli_srcs})
target_link_libraries(trajgen_cli PUBLIC trajgen_model trajgen_verify ${CMAKE_DL_LIBS})
target_include_directories(trajgen_cli PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_compile_options(trajgen_cli PRIVATE -Wall -Wextra)
add_executable(trajgen ${PROJECT_SOURCE_DIR}/generator/cli/main.cpp)
target_link_libraries(trajgen PRIVATE trajgen_cli)
target_compile_options(trajgen PRIVATE -Wall -Wextra)

add_subdirectory(runtime)

option(TRAJGEN_BUILD_TESTS "Build the Catch2 test suite" ON)
if(TRAJGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(TRAJGEN_BUILD_BENCH "Build the benchmarks" OFF)
if(TRAJGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
