# A flight application that uses trajgen as a package (issue 10): one
# executable with the solvers of two geometric specs and of one
# optimal-control spec (issue 11), generated at build time.
#
#   cmake --install <trajgen build> --prefix <prefix>
#   cmake -S examples/flight_app -B build-app -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-app && build-app/flight_app
#
# or, without installing, with the trajgen sources in the same build:
#   cmake -S examples/flight_app -B build-app -DTRAJGEN_SOURCE=<trajgen sources>
cmake_minimum_required(VERSION 3.25)
project(flight_app LANGUAGES C)

set(TRAJGEN_SOURCE "" CACHE PATH "trajgen sources to add_subdirectory() instead of find_package(trajgen)")
if(TRAJGEN_SOURCE)
  add_subdirectory(${TRAJGEN_SOURCE} trajgen EXCLUDE_FROM_ALL)
else()
  find_package(trajgen CONFIG REQUIRED)
endif()

# The specs: the trajgen repository's problems/ by default.
set(FLIGHT_APP_SPECS ${CMAKE_CURRENT_SOURCE_DIR}/../../problems CACHE PATH
    "folder of ascent_n10.json, ascent_n30.json, ocp_n30.json")

# One solver per spec; every C name carries the spec's name, so both link
# into one program. (STATIC is the default; OBJECT shown for the second.)
trajgen_add_solver(solver_n10 SPEC ${FLIGHT_APP_SPECS}/ascent_n10.json STATIC)
trajgen_add_solver(solver_n30 SPEC ${FLIGHT_APP_SPECS}/ascent_n30.json OBJECT)
# The optimal-control kind: ocp_leg.c includes "tg_ocp_solve.h", which the
# target's include path makes this spec's.
trajgen_add_solver(solver_ocp SPEC ${FLIGHT_APP_SPECS}/ocp_n30.json)

add_executable(flight_app main.c ocp_leg.c)
set_target_properties(flight_app PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(flight_app PRIVATE solver_n10 solver_n30 solver_ocp)
