# The controllers, the one controller factory, the run configuration and the run loop: what xpmarl-sumo,
# xpmarl-eval and the Python module share. CLI11-free; xpmarl-sumo's command line is its own library.
file(GLOB XPMARL_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM XPMARL_CONTROLLER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/xpmarl_sumo_main.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/run_command_line.cpp)
add_library(xpmarl_controllers STATIC ${XPMARL_CONTROLLER_SOURCES})
target_include_directories(xpmarl_controllers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(xpmarl_controllers PUBLIC xpmarl xpmarl_rl)
# The shipped trained policies, network and scenarios of this checkout: a run's defaults (run_config.h).
target_compile_definitions(xpmarl_controllers PRIVATE XPMARL_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/sumo_net/scenarios"
  XPMARL_MODELS_DIR="${CMAKE_SOURCE_DIR}/models" XPMARL_DEFAULT_NET="${CMAKE_SOURCE_DIR}/sumo_net/cpm.net.xml"
  XPMARL_GUI_SETTINGS="${CMAKE_SOURCE_DIR}/sumo_net/xpmarl_view.settings.xml")
# The Python module links these objects into a shared library.
set_target_properties(xpmarl_controllers PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(xpmarl_sumo_cli STATIC run_command_line.cpp)
target_link_libraries(xpmarl_sumo_cli PUBLIC xpmarl_controllers xpmarl_cli)

add_executable(xpmarl-sumo xpmarl_sumo_main.cpp)
target_link_libraries(xpmarl-sumo PRIVATE xpmarl_sumo_cli)
set_target_properties(xpmarl-sumo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
