tandem_test(rehearsal_test SOURCES sensing_loop_test.cpp rehearsal_test.cpp scenario_test.cpp
            safety_monitor_test.cpp bed_volume_sweep_test.cpp pile_volume_sweep_test.cpp
            presence_sweep_test.cpp sweep_test.cpp mutant_campaign_test.cpp corpus_test.cpp
            restatement_test.cpp replay_test.cpp
            DEPS tandem_rehearsal)
