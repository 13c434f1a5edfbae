tandem_test(rehearsal_test SOURCES sensing_loop_test.cpp rehearsal_test.cpp scenario_test.cpp
            safety_monitor_test.cpp bed_volume_sweep_test.cpp pile_volume_sweep_test.cpp
            presence_sweep_test.cpp sweep_test.cpp mutant_campaign_test.cpp corpus_test.cpp
            restatement_test.cpp replay_test.cpp shared_prefix_test.cpp
            DEPS tandem_rehearsal)
# Against a real PostgreSQL server the test starts (tests/support/postgres_server.hpp).
tandem_test(postgres_rehearsal_test SOURCES postgres_rehearsal_test.cpp
            DEPS tandem_rehearsal tandem_planner_offline tandem_planner_compile tandem_test_postgres)
