tandem_library(terrain SOURCES heightfield.cpp containers.cpp)
