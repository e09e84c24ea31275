find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module; sources are tests/<module>/*_test.cpp (mirroring the tree).
function(fc_add_test_suite name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  fc_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    FC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FC_CLI_PATH="$<$<TARGET_EXISTS:forcecell>:$<TARGET_FILE:forcecell>>")
  # runs record into the default skill library: the build's own, never the user's
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900
                       ENVIRONMENT "XDG_DATA_HOME=${PROJECT_BINARY_DIR}/test-data-home")
endfunction()

fc_add_test_suite(fc_station_tests station fc_station)
fc_add_test_suite(fc_control_tests backend/control fc_control)
fc_add_test_suite(fc_estimation_tests backend/estimation fc_estimation fc_sim)
fc_add_test_suite(fc_sim_tests backend/sim fc_sim)
fc_add_test_suite(fc_render_tests backend/render fc_render fc_skills)
fc_add_test_suite(fc_skills_tests backend/skills fc_skills)
fc_add_test_suite(fc_service_tests backend/service fc_service)
fc_add_test_suite(fc_library_tests backend/library fc_library)
if(TARGET fc_library_tests AND TARGET forcecell)
  add_dependencies(fc_library_tests forcecell)
endif()
# only the test links Qt (QtScxml loads and runs the generated SCXML); fc_codegen does not
find_package(Qt6 REQUIRED COMPONENTS Scxml)
fc_add_test_suite(fc_codegen_tests backend/codegen fc_codegen Qt6::Scxml)
fc_add_test_suite(fc_integration_tests integration fc_service)
if(TARGET fc_integration_tests AND TARGET forcecell)
  add_dependencies(fc_integration_tests forcecell)
endif()

if(FORCECELL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
  foreach(src IN LISTS bench_srcs)
    get_filename_component(n ${src} NAME_WE)
    if(n STREQUAL "studio_bench" AND NOT TARGET fc_studio)
      continue()
    endif()
    add_executable(${n} ${src})
    fc_target_defaults(${n})
    if(n STREQUAL "studio_bench")
      target_link_libraries(${n} PRIVATE fc_studio)  # fc_render comes first through it
    endif()
    target_link_libraries(${n} PRIVATE fc_render fc_service benchmark::benchmark benchmark::benchmark_main)
    target_compile_definitions(${n} PRIVATE FC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# tests/gui: forcecell-studio's document, models and widgets under Qt's offscreen platform.
file(GLOB gui_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*_test.cpp)
if(gui_test_srcs AND TARGET fc_studio)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(fc_gui_tests ${gui_test_srcs})
  fc_target_defaults(fc_gui_tests)
  target_link_libraries(fc_gui_tests PRIVATE fc_studio Qt6::Test GTest::gtest GTest::gtest_main)
  target_compile_definitions(fc_gui_tests PRIVATE FC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FC_GUI_ARTIFACT_DIR="${PROJECT_BINARY_DIR}/test-artifacts/gui"
    FC_STUDIO_PATH="$<TARGET_FILE:forcecell-studio>"
    FC_CLI_PATH="$<TARGET_FILE:forcecell>")
  add_dependencies(fc_gui_tests forcecell-studio forcecell)
  gtest_discover_tests(fc_gui_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_DATA_HOME=${PROJECT_BINARY_DIR}/test-data-home")
endif()
