tandem_library(common
  SOURCES diagnostic.cpp flag_value.cpp suggest.cpp json_reader.cpp file_io.cpp
  DEPS nlohmann_json::nlohmann_json)
