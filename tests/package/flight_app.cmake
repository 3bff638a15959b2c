# cmake -DBUILD_DIR=<trajgen build> -DSOURCE_DIR=<trajgen sources> -DWORK=<scratch>
#       [-DGENERATOR=<cmake generator>] -P flight_app.cmake
# The CMake package (issue 10), as a user meets it: install the trajgen build
# into a fresh prefix, move the prefix (relocatable), configure and build
# examples/flight_app (two geometric specs and the optimal-control ocp_n30,
# generated at build time) from a clean folder against it, run it (exit 0:
# the three solves feasible), change one spec and check
# that the build generates and compiles that solver again, and run the
# installed `trajgen solve` (templates and runtime embedded, no source tree).
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/staged)
file(RENAME ${WORK}/staged ${WORK}/prefix)
set(prefix ${WORK}/prefix)
foreach(f bin/trajgen include/trajgen/tg_runtime.h include/trajgen/tg_types.h share/trajgen/runtime/tg_scp.c
        share/trajgen/runtime/ocp/tg_ocp_solve.c share/trajgen/runtime/ocp/tg_ocp_solve.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB_RECURSE config ${prefix}/*/trajgenConfig.cmake)
if(NOT config)
  message(FATAL_ERROR "not installed: trajgenConfig.cmake")
endif()

# The specs the example builds, copied so that one can be changed.
file(MAKE_DIRECTORY ${WORK}/specs)
file(COPY ${SOURCE_DIR}/problems/ascent_n10.json ${SOURCE_DIR}/problems/ascent_n30.json
     ${SOURCE_DIR}/problems/ocp_n30.json DESTINATION ${WORK}/specs)
set(gen_args "")
if(GENERATOR)
  set(gen_args -G ${GENERATOR})
endif()
run("configuring examples/flight_app" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/flight_app -B ${WORK}/app ${gen_args}
    -DCMAKE_PREFIX_PATH=${prefix} -DFLIGHT_APP_SPECS=${WORK}/specs)
run("building examples/flight_app" ${CMAKE_COMMAND} --build ${WORK}/app -j2)
run("flight_app" ${WORK}/app/flight_app)
message(STATUS "flight_app:\n${run_output}")
foreach(spec ascent_n10 ascent_n30 ocp_n30)
  if(NOT run_output MATCHES "${spec}: feasible")
    message(FATAL_ERROR "flight_app: ${spec} not feasible")
  endif()
endforeach()

# A changed spec is generated again at build time (and only that one).
file(READ ${WORK}/specs/ascent_n10.json spec)
string(REPLACE "\"max_iterations\": 90" "\"max_iterations\": 91" changed "${spec}")
if(changed STREQUAL spec)
  message(FATAL_ERROR "ascent_n10.json: no \"max_iterations\": 90 to change")
endif()
file(WRITE ${WORK}/specs/ascent_n10.json "${changed}")
run("rebuilding examples/flight_app" ${CMAKE_COMMAND} --build ${WORK}/app -j2)
set(rebuild_output "${run_output}")
file(GLOB_RECURSE layout ${WORK}/app/*/ascent_n10/tg_layout.h)
file(STRINGS ${layout} max_line REGEX "TG_SCP_MAX_ITERATIONS ")
if(NOT max_line MATCHES " 91$")
  message(FATAL_ERROR "the changed spec was not generated again: ${max_line}\n${rebuild_output}")
endif()
if(rebuild_output MATCHES "spec ascent_n30" OR rebuild_output MATCHES "spec ocp_n30")
  message(FATAL_ERROR "the unchanged spec was generated again:\n${rebuild_output}")
endif()
run("flight_app after the change" ${WORK}/app/flight_app)

# The installed tool on its own: solve compiles its embedded runtime.
file(MAKE_DIRECTORY ${WORK}/cache)
set(ENV{TRAJGEN_CACHE_DIR} ${WORK}/cache)
run("installed trajgen solve" ${prefix}/bin/trajgen solve ${SOURCE_DIR}/problems/ascent_n10.json
    ${SOURCE_DIR}/problems/scenarios/example.json -o ${WORK}/trajectory.json)
file(READ ${WORK}/trajectory.json trajectory)
string(JSON status GET "${trajectory}" status)
if(NOT status STREQUAL "feasible")
  message(FATAL_ERROR "installed trajgen solve: ${status}")
endif()
message(STATUS "installed trajgen solve: ${status}")
