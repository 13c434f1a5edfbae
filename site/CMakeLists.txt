tandem_library(site
  SOURCES diagnostic.cpp flag_value.cpp site.cpp json_reader.cpp site_loader.cpp
          site_sections.cpp site_records.cpp site_checks.cpp site_terrain.cpp site_safety.cpp site_sensors.cpp suggest.cpp
  DEPS nlohmann_json::nlohmann_json)
