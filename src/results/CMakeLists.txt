add_library(stokeslux_results STATIC simulation.cpp channels.cpp tally.cpp checks.cpp format.cpp
                                    quantities.cpp)
target_link_libraries(stokeslux_results PUBLIC stokeslux_scene fmt::fmt)
