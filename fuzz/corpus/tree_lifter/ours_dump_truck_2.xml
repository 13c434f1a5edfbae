<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="dump_truck_2_BT">
  <BehaviorTree ID="dump_truck_2_BT">
    <Sequence>
      <DBWriter input_value="false" mongo_param_name="DUMPTRUCK_2_AT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
      <DBWriter input_value="false" mongo_param_name="DUMPTRUCK_2_LEFT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
      <DBWriter input_value="false" mongo_param_name="EXCAVATOR_LOADED_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
      <DBWriter input_value="false" mongo_param_name="EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
      <ReactiveSequence>
        <RetryUntilSuccessful num_attempts="-1">
          <Sequence>
            <DBReader mongo_param_name="DUMPTRUCK_1_LEFT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="DUMPTRUCK_1_LEFT_LOADING_SITE_FLG"/>
            <DBReader mongo_param_name="EXCAVATOR_INITIAL_POSE_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="EXCAVATOR_INITIAL_POSE_FLG"/>
            <DBReader mongo_param_name="EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG"/>
            <ConditionalExpression conditional_expression="EXCAVATOR_INITIAL_POSE_FLG == true and EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG == true and DUMPTRUCK_1_LEFT_LOADING_SITE_FLG == true"/>
          </Sequence>
        </RetryUntilSuccessful>
        <Sequence>
          <MachineCommand model_name="mst110cr_2" record_name="LOAD_PATH" command="follow_waypoints"/>
          <MachineCommand model_name="mst110cr_2" record_name="SWING_ANGLE_LOADING" command="swing"/>
          <DBWriter input_value="false" mongo_param_name="EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
          <DBWriter input_value="true" mongo_param_name="DUMPTRUCK_2_AT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
        </Sequence>
      </ReactiveSequence>
      <ReactiveSequence>
        <RetryUntilSuccessful num_attempts="-1">
          <Sequence>
            <DBReader mongo_param_name="EXCAVATOR_INITIAL_POSE_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="EXCAVATOR_INITIAL_POSE_FLG"/>
            <DBReader mongo_param_name="EXCAVATOR_LOADED_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="EXCAVATOR_LOADED_DUMPTRUCK_2_FLG"/>
            <DBReader mongo_param_name="SENSING_LOADED_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="SENSING_LOADED_FLG"/>
            <ConditionalExpression conditional_expression="SENSING_LOADED_FLG == true and EXCAVATOR_LOADED_DUMPTRUCK_2_FLG == true and EXCAVATOR_INITIAL_POSE_FLG == true"/>
          </Sequence>
        </RetryUntilSuccessful>
        <Sequence>
          <DBWriter input_value="false" mongo_param_name="DUMPTRUCK_2_AT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
          <MachineCommand model_name="mst110cr_2" record_name="RELEASE_PATH" command="follow_waypoints"/>
          <MachineCommand model_name="mst110cr_2" record_name="SWING_ANGLE_FRONT" command="swing"/>
          <DBWriter input_value="true" mongo_param_name="DUMPTRUCK_2_LEFT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
        </Sequence>
      </ReactiveSequence>
      <Sequence>
        <MachineCommand model_name="mst110cr_2" record_name="release_angle_1" command="set_vessel_angle"/>
        <MachineCommand model_name="mst110cr_2" record_name="release_angle_2" command="set_vessel_angle"/>
        <DBWriter input_value="false" mongo_param_name="EXCAVATOR_LOADED_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
      </Sequence>
      <ReactiveSequence>
        <RetryUntilSuccessful num_attempts="-1">
          <Sequence>
            <DBReader mongo_param_name="DUMPTRUCK_1_LEFT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="DUMPTRUCK_1_LEFT_LOADING_SITE_FLG"/>
            <DBReader mongo_param_name="EXCAVATOR_INITIAL_POSE_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="EXCAVATOR_INITIAL_POSE_FLG"/>
            <DBReader mongo_param_name="EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG"/>
            <ConditionalExpression conditional_expression="EXCAVATOR_INITIAL_POSE_FLG == true and EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG == true and DUMPTRUCK_1_LEFT_LOADING_SITE_FLG == true"/>
          </Sequence>
        </RetryUntilSuccessful>
        <Sequence>
          <DBWriter input_value="false" mongo_param_name="DUMPTRUCK_2_LEFT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
          <MachineCommand model_name="mst110cr_2" record_name="RETURN_PATH" command="follow_waypoints"/>
          <MachineCommand model_name="mst110cr_2" record_name="SWING_ANGLE_LOADING" command="swing"/>
          <DBWriter input_value="false" mongo_param_name="EXCAVATOR_READY_FOR_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
          <DBWriter input_value="true" mongo_param_name="DUMPTRUCK_2_AT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
        </Sequence>
      </ReactiveSequence>
      <ReactiveSequence>
        <RetryUntilSuccessful num_attempts="-1">
          <Sequence>
            <DBReader mongo_param_name="EXCAVATOR_INITIAL_POSE_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="EXCAVATOR_INITIAL_POSE_FLG"/>
            <DBReader mongo_param_name="EXCAVATOR_LOADED_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="EXCAVATOR_LOADED_DUMPTRUCK_2_FLG"/>
            <DBReader mongo_param_name="SENSING_LOADED_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="SENSING_LOADED_FLG"/>
            <ConditionalExpression conditional_expression="SENSING_LOADED_FLG == true and EXCAVATOR_LOADED_DUMPTRUCK_2_FLG == true and EXCAVATOR_INITIAL_POSE_FLG == true"/>
          </Sequence>
        </RetryUntilSuccessful>
        <Sequence>
          <DBWriter input_value="false" mongo_param_name="DUMPTRUCK_2_AT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
          <MachineCommand model_name="mst110cr_2" record_name="RELEASE_PATH" command="follow_waypoints"/>
          <MachineCommand model_name="mst110cr_2" record_name="SWING_ANGLE_FRONT" command="swing"/>
          <DBWriter input_value="true" mongo_param_name="DUMPTRUCK_2_LEFT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
        </Sequence>
      </ReactiveSequence>
      <Sequence>
        <MachineCommand model_name="mst110cr_2" record_name="release_angle_1" command="set_vessel_angle"/>
        <MachineCommand model_name="mst110cr_2" record_name="release_angle_2" command="set_vessel_angle"/>
        <DBWriter input_value="false" mongo_param_name="EXCAVATOR_LOADED_DUMPTRUCK_2_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
      </Sequence>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="ConditionalExpression">
      <input_port name="conditional_expression" type="std::string"/>
    </Action>
    <Action ID="DBReader">
      <input_port name="mongo_record_name" type="std::string" default="GLOBAL_BLACKBOARD"/>
      <input_port name="mongo_param_name" type="std::string"/>
      <input_port name="output_port" type="std::string"/>
    </Action>
    <Action ID="DBWriter">
      <input_port name="input_value" type="std::string"/>
      <input_port name="mongo_record_name" type="std::string" default="GLOBAL_BLACKBOARD"/>
      <input_port name="mongo_param_name" type="std::string"/>
    </Action>
    <Action ID="MachineCommand">
      <input_port name="model_name" type="std::string"/>
      <input_port name="record_name" type="std::string"/>
      <input_port name="command" type="std::string"/>
      <input_port name="plan_only" type="bool" default="false"/>
    </Action>
  </TreeNodesModel>
</root>
