tandem_library(site
  SOURCES site.cpp site_loader.cpp site_sections.cpp site_records.cpp site_checks.cpp
          site_terrain.cpp site_safety.cpp site_sensors.cpp safety_check.cpp reach.cpp
          polygon_cells.cpp
  DEPS tandem_common)
