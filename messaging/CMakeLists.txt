# messaging/: LCM types, the bus, log files, replay (issue #6).
#
# The message types live in types/*.lcm (package sampleline_lcm). lcm-gen turns them into
# C++ headers and Java classes in the BUILD tree at build time; generated code is never
# committed. lcm-gen 1.3.1 ships no CMake support (docs/platform-notes.md), hence the custom
# commands.

set(SAMPLELINE_LCM_TYPES
    figure_t
    check_result_t
    primary_cut_t
    vezin_phase_t
    vezin_cut_t
    increment_result_t
    cycle_summary_t
    station_state_t
    pile_profile_t
    alarm_t
    twin_status_t)

set(lcm_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(lcm_java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
set(lcm_files)
set(lcm_headers)
set(lcm_java_sources)
foreach(type ${SAMPLELINE_LCM_TYPES})
  list(APPEND lcm_files ${CMAKE_CURRENT_SOURCE_DIR}/types/${type}.lcm)
  list(APPEND lcm_headers ${lcm_gen_dir}/sampleline_lcm/${type}.hpp)
  list(APPEND lcm_java_sources ${lcm_java_dir}/sampleline_lcm/${type}.java)
endforeach()

# One OUTPUT per generated header, so that a change to any .lcm file regenerates them all.
add_custom_command(
  OUTPUT ${lcm_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${lcm_gen_dir}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${lcm_gen_dir} ${lcm_files}
  DEPENDS ${lcm_files}
  COMMENT "lcm-gen: C++ headers of sampleline_lcm"
  VERBATIM)
add_custom_target(sampleline_lcm_cpp DEPENDS ${lcm_headers})

add_library(sampleline_messaging
  channels.cc
  lcm_bus.cc
  lcm_url.cc
  log_file.cc
  codec.cc
  decoder.cc
  publisher.cc
  pile_tracker.cc
  rate_limited_bus.cc
  replay.cc
  log_pacer.cc
  log_window.cc
  observer_feed.cc
  sequence_tracker.cc
  timeline.cc
  udpm_receiver.cc
  wire_check.cc
  ${lcm_headers})
add_dependencies(sampleline_messaging sampleline_lcm_cpp)
target_include_directories(sampleline_messaging PUBLIC ${PROJECT_SOURCE_DIR})
# SYSTEM: the generated code has old-style casts; our warnings must not apply to it.
target_include_directories(sampleline_messaging SYSTEM PUBLIC ${lcm_gen_dir})
# Of the plant, messaging uses the event structs of plant_models/line_events.h and their
# names (plant::ToString: one spelling of a mode, severity or verdict, issue #11).
target_link_libraries(sampleline_messaging PUBLIC sampleline_plant_models sampleline_kernel lcm::lcm
                                                   Threads::Threads)
sampleline_warnings(sampleline_messaging)

# The Java classes in a jar, for lcm-spy (messaging/README.md has the launch command).
find_file(LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_program(JAVAC_EXECUTABLE javac)
find_program(JAR_EXECUTABLE jar)
if(LCM_JAR AND JAVAC_EXECUTABLE AND JAR_EXECUTABLE)
  set(lcm_jar ${CMAKE_CURRENT_BINARY_DIR}/sampleline_lcm.jar)
  set(lcm_classes_dir ${CMAKE_CURRENT_BINARY_DIR}/java_classes)
  add_custom_command(
    OUTPUT ${lcm_jar}
    BYPRODUCTS ${lcm_java_sources}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${lcm_java_dir} ${lcm_classes_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${lcm_java_dir} ${lcm_classes_dir}
    COMMAND ${LCM_GEN} --java --jpath ${lcm_java_dir} ${lcm_files}
    COMMAND ${JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${lcm_classes_dir} ${lcm_java_sources}
    COMMAND ${JAR_EXECUTABLE} cf ${lcm_jar} -C ${lcm_classes_dir} .
    DEPENDS ${lcm_files}
    COMMENT "lcm-gen + javac: sampleline_lcm.jar for lcm-spy"
    VERBATIM)
  add_custom_target(sampleline_lcm_jar ALL DEPENDS ${lcm_jar})
  set(SAMPLELINE_LCM_JAR ${lcm_jar} CACHE INTERNAL "jar of the generated Java LCM types")
else()
  message(STATUS "messaging: no javac/jar or lcm.jar; the lcm-spy jar is not built")
endif()

# Python types for the log reader (python/sampleline_log.py): lcm-gen -p, build tree only.
set(lcm_python_dir ${PROJECT_BINARY_DIR}/python)
set(lcm_python_modules ${lcm_python_dir}/sampleline_lcm/__init__.py)
foreach(type ${SAMPLELINE_LCM_TYPES})
  list(APPEND lcm_python_modules ${lcm_python_dir}/sampleline_lcm/${type}.py)
endforeach()
add_custom_command(
  OUTPUT ${lcm_python_modules}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${lcm_python_dir}/sampleline_lcm
  COMMAND ${LCM_GEN} -p --ppath ${lcm_python_dir} ${lcm_files}
  DEPENDS ${lcm_files}
  COMMENT "lcm-gen: Python types of sampleline_lcm"
  VERBATIM)
add_custom_target(sampleline_lcm_python ALL DEPENDS ${lcm_python_modules})
set(SAMPLELINE_PYTHON_DIR ${lcm_python_dir} CACHE INTERNAL "generated Python types")
install(DIRECTORY ${lcm_python_dir}/sampleline_lcm DESTINATION share/sampleline/python)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/python/sampleline_log.py
        DESTINATION share/sampleline/python)
install(FILES ${PROJECT_SOURCE_DIR}/python/lcm_eventlog.py
              ${PROJECT_SOURCE_DIR}/python/channel_files.py
        DESTINATION share/sampleline/python)
