add_executable(xpmarl-bench-cosim bench_cosim.cpp)
target_link_libraries(xpmarl-bench-cosim PRIVATE xpmarl_controllers)
set_target_properties(xpmarl-bench-cosim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(xpmarl-bench-cosim PRIVATE XPMARL_DEFAULT_NET_DIR="${CMAKE_SOURCE_DIR}/sumo_net")

add_executable(xpmarl-bench-xp bench_xp_decision.cpp)
target_link_libraries(xpmarl-bench-xp PRIVATE xpmarl)
set_target_properties(xpmarl-bench-xp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
