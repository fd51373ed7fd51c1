# The Python module xpmarl_sumo (pybind11, Debian pybind11-dev + python3-dev) in build/python/:
# PYTHONPATH=build/python /usr/bin/python3 -c "import xpmarl_sumo". Built for Debian's own Python (numpy,
# pytest come from Debian), not for whatever python3 comes first on PATH. Links no CLI11.
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(xpmarl_sumo xpmarl_sumo_module.cpp parallel_env.cpp xp_stages.cpp)
target_link_libraries(xpmarl_sumo PRIVATE xpmarl_controllers)
set_target_properties(xpmarl_sumo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
