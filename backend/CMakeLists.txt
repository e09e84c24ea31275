# Core backend targets link no Qt (STYLE.md 5); only fc_service does.

# fc_module(<target> <dir> PUBLIC <deps...> [PRIVATE <deps...>]): a static library of
# <dir>/*.cpp (an interface library while the folder has no sources yet).
function(fc_module target dir)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(srcs)
    add_library(${target} STATIC ${srcs})
    fc_target_defaults(${target})
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  else()
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE ${ARG_PUBLIC} ${ARG_PRIVATE})
  endif()
endfunction()

fc_module(fc_control control PUBLIC fc_station)
fc_module(fc_estimation estimation PUBLIC fc_control)
fc_module(fc_sim sim PUBLIC fc_station fc_control mujoco::mujoco)
fc_module(fc_skills skills PUBLIC fc_control fc_estimation fc_sim tinyxml2::tinyxml2)
find_package(SQLite3 REQUIRED)
fc_module(fc_library library PUBLIC fc_skills SQLite::SQLite3)
fc_module(fc_service service PUBLIC fc_skills nlohmann_json::nlohmann_json PRIVATE Qt6::Gui)

file(GLOB FC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(FC_CLI_SOURCES)
  add_executable(forcecell ${FC_CLI_SOURCES})
  fc_target_defaults(forcecell)
  target_link_libraries(forcecell PRIVATE fc_service fc_library CLI11::CLI11)
endif()

# STYLE.md 5: the core must not link Qt. Checked at configure time.
foreach(core fc_station fc_control fc_estimation fc_sim fc_skills fc_library)
  get_target_property(libs ${core} LINK_LIBRARIES)
  get_target_property(ilibs ${core} INTERFACE_LINK_LIBRARIES)
  foreach(l IN LISTS libs ilibs)
    if(l MATCHES "Qt")
      message(FATAL_ERROR "${core} links ${l}: core targets must not use Qt")
    endif()
  endforeach()
endforeach()
