file(GLOB XPMARL_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM XPMARL_CONTROLLER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/xpmarl_sumo_main.cpp)
add_library(xpmarl_controllers STATIC ${XPMARL_CONTROLLER_SOURCES})
target_include_directories(xpmarl_controllers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(xpmarl_controllers PUBLIC xpmarl)

add_executable(xpmarl-sumo xpmarl_sumo_main.cpp)
target_link_libraries(xpmarl-sumo PRIVATE xpmarl_controllers)
set_target_properties(xpmarl-sumo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
