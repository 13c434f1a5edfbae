tandem_library(terrain SOURCES heightfield.cpp)
