tandem_test(hal_can_test
  SOURCES can_codec_test.cpp can_e2e_test.cpp can_multi_frame_test.cpp can_cannelloni_test.cpp
          can_udp_transport_test.cpp can_machine_test.cpp can_executor_test.cpp can_bus_bridge_test.cpp
  DEPS tandem_hal_can tandem_executor tandem_site)

tandem_test(hal_test SOURCES tick_scheduler_test.cpp machine_mailbox_test.cpp DEPS tandem_hal)
