# The command-line pieces every program shares (CLI11). Programs link it; the library and the Python module do not.
add_library(xpmarl_cli STATIC cli.cpp)
target_include_directories(xpmarl_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(xpmarl_cli PUBLIC xpmarl CLI11::CLI11)
