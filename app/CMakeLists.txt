# forcecell-studio: Qt Widgets over the backend API (STYLE.md 5). fc_studio holds the
# document, item models and widgets (tests link it); the executable is main.cpp only.
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts)
set(CMAKE_AUTOMOC ON)
add_library(fc_studio STATIC
  studio_document.cpp station_tree_model.cpp property_panel.cpp viewport.cpp main_window.cpp
  studio_document.h station_tree_model.h property_panel.h viewport.h main_window.h
  skill_composer.cpp skill_composer_widget.cpp library_browser.cpp
  skill_composer.h skill_composer_widget.h library_browser.h
  assembly_tree.cpp assembly_graph_view.cpp sequence_panel.cpp object_dialogs.cpp
  assembly_tree.h assembly_graph_view.h sequence_panel.h object_dialogs.h
  run_controller.cpp run_panel.cpp run_controller.h run_panel.h
  jog.cpp jog_panel.cpp jog.h jog_panel.h snapping.cpp snapping.h gizmo.cpp gizmo.h)
fc_target_defaults(fc_studio)
# fc_render first on the link line (STACK-NOTES "Rendering": OSMesa before Qt's libOpenGL)
target_link_libraries(fc_studio PUBLIC fc_render fc_sim fc_station tinyxml2::tinyxml2 Qt6::Widgets)
# the skill composer and the library browser (skill loader, state machines, SkillLibrary)
target_link_libraries(fc_studio PUBLIC fc_library fc_skills)
# the Run dock: the executor on a worker thread, the run report (fc_service's WriteRunReport)
# and live plots (QtCharts)
target_link_libraries(fc_studio PUBLIC fc_service Qt6::Charts)

add_executable(forcecell-studio main.cpp)
fc_target_defaults(forcecell-studio)
target_link_libraries(forcecell-studio PRIVATE fc_studio)
