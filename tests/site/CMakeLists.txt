tandem_test(site_test SOURCES site_loader_test.cpp site_test.cpp site_geometry_test.cpp
                             safety_check_test.cpp reach_test.cpp polygon_cells_test.cpp
            DEPS tandem_site)
