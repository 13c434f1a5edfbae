# tandem.dbc is built into the program (the codec reads it at start), so the catalog
# and the code cannot drift apart and nothing needs a data directory at run time.
set(dbc_file ${CMAKE_CURRENT_SOURCE_DIR}/tandem.dbc)
file(READ ${dbc_file} TANDEM_DBC_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dbc_file})
configure_file(dbc_embedded.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/dbc_embedded.cpp @ONLY)

tandem_library(hal_can
  SOURCES frame.cpp dbc.cpp e2e.cpp multi_frame.cpp cannelloni.cpp messages.cpp link.cpp
          in_process_bus.cpp bus_bridge.cpp udp_transport.cpp socketcan_transport.cpp can_machine.cpp
          ecu.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/dbc_embedded.cpp
  DEPS tandem_hal)
