# pe_logtools: reading pe_run logs (lcm-logger files) and live traffic into one episode's
# messages, the logged scenario, the summary and the determinism check; pe_log is the command.
# pe_view links the library too.
add_library(pe_logtools STATIC episode_log.cpp logged_scenario.cpp summary.cpp check.cpp
  telemetry_table.cpp)
target_include_directories(pe_logtools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_logtools PUBLIC pe_lcmtypes pe_common pe_mapio pe_simcore
  nlohmann_json::nlohmann_json)

add_executable(pe_log main.cpp)
target_link_libraries(pe_log PRIVATE pe_logtools CLI11::CLI11)
install(TARGETS pe_log RUNTIME DESTINATION bin)

# Optional: Java classes of the project's messages, so that lcm-spy (Debian's liblcm-java) decodes
# every channel. Off by default: it needs liblcm-java and a JDK, which CI does not install.
#   cmake -DPE_LCM_JAVA=ON ...; cmake --build build --target pe_lcmtypes_jar
#   CLASSPATH=build/lcmtypes_java/pe_lcmtypes.jar lcm-spy --lcm-url=URL
option(PE_LCM_JAVA "Build build/lcmtypes_java/pe_lcmtypes.jar for lcm-spy" OFF)
if(PE_LCM_JAVA)
  # What is missing is named, and the option switches itself off, so that the build folder stays
  # usable (a failed configure would fail every later build in it).
  find_package(Java 11 COMPONENTS Development)
  find_file(PE_LCM_JAR lcm.jar PATHS /usr/share/java)
  set(pe_java_missing)
  if(NOT Java_JAVAC_EXECUTABLE OR NOT Java_JAR_EXECUTABLE)
    list(APPEND pe_java_missing "a JDK (Debian package default-jdk-headless)")
  endif()
  if(NOT PE_LCM_JAR)
    list(APPEND pe_java_missing "/usr/share/java/lcm.jar (Debian package liblcm-java)")
  endif()
  if(pe_java_missing)
    list(JOIN pe_java_missing " and " pe_java_missing_text)
    message(WARNING "PE_LCM_JAVA: ${pe_java_missing_text} not found, so pe_lcmtypes.jar is not "
                    "built and PE_LCM_JAVA is set back to OFF. tools/setup.sh --java installs "
                    "what lcm-spy needs and builds the jar.")
    set(PE_LCM_JAVA OFF CACHE BOOL "Build build/lcmtypes_java/pe_lcmtypes.jar for lcm-spy" FORCE)
    unset(PE_LCM_JAR CACHE)
  endif()
endif()
if(PE_LCM_JAVA)
  file(GLOB PE_JAVA_LCM_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lcmtypes/*.lcm)
  set(PE_JAVA_DIR ${CMAKE_BINARY_DIR}/lcmtypes_java)
  set(PE_JAVA_SOURCES)
  foreach(lcm_file ${PE_JAVA_LCM_FILES})
    get_filename_component(name ${lcm_file} NAME_WE)
    list(APPEND PE_JAVA_SOURCES ${PE_JAVA_DIR}/src/pe/${name}.java)
  endforeach()
  add_custom_command(
    OUTPUT ${PE_JAVA_DIR}/pe_lcmtypes.jar
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${PE_JAVA_DIR}/src ${PE_JAVA_DIR}/classes
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PE_JAVA_DIR}/src ${PE_JAVA_DIR}/classes
    COMMAND ${LCM_GEN} --java --jpath ${PE_JAVA_DIR}/src ${PE_JAVA_LCM_FILES}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${PE_LCM_JAR} -d ${PE_JAVA_DIR}/classes
            ${PE_JAVA_SOURCES}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${PE_JAVA_DIR}/pe_lcmtypes.jar -C ${PE_JAVA_DIR}/classes .
    DEPENDS ${PE_JAVA_LCM_FILES}
    COMMENT "lcm-gen --java + javac: pe_lcmtypes.jar for lcm-spy")
  add_custom_target(pe_lcmtypes_jar ALL DEPENDS ${PE_JAVA_DIR}/pe_lcmtypes.jar)
endif()
