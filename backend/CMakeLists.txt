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
fc_module(fc_codegen codegen PUBLIC fc_skills tinyxml2::tinyxml2)
# The renderer (MuJoCo's visualisation through OSMesa, PNG by libpng; no Qt): a library of
# its own, first on the command's link line (STACK-NOTES "Rendering").
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
fc_module(fc_render render PUBLIC fc_sim PRIVATE PkgConfig::OSMESA PNG::PNG)
# The service's HTTP API (QtHttpServer, only here) with its OpenAPI document embedded: the
# generated header is rewritten when openapi.json changes (a configure dependency).
find_package(Qt6 REQUIRED COMPONENTS HttpServer)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/service/openapi.json)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/service/openapi.json FC_OPENAPI_JSON)
configure_file(service/openapi.h.in ${PROJECT_BINARY_DIR}/generated/forcecell/service_openapi.h @ONLY)
fc_module(fc_service service PUBLIC fc_skills fc_library fc_codegen nlohmann_json::nlohmann_json
          PRIVATE Qt6::Gui Qt6::HttpServer)

file(GLOB FC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(FC_CLI_SOURCES)
  add_executable(forcecell ${FC_CLI_SOURCES})
  fc_target_defaults(forcecell)
  target_link_libraries(forcecell PRIVATE fc_render fc_service fc_library fc_codegen CLI11::CLI11)
endif()

# STYLE.md 5: the core must not link Qt. Checked at configure time.
foreach(core fc_station fc_control fc_estimation fc_sim fc_skills fc_library fc_codegen fc_render)
  get_target_property(libs ${core} LINK_LIBRARIES)
  get_target_property(ilibs ${core} INTERFACE_LINK_LIBRARIES)
  foreach(l IN LISTS libs ilibs)
    if(l MATCHES "Qt")
      message(FATAL_ERROR "${core} links ${l}: core targets must not use Qt")
    endif()
  endforeach()
endforeach()
