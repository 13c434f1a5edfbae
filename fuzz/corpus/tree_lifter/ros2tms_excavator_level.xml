<?xml version="1.0" encoding="UTF-8"?>
<root main_tree_to_execute="excavator_BT">
  <BehaviorTree ID="excavator_BT">
    <Sequence>
      <Action ID="MongoValueWriter" input_value="false" mongo_param_name="EXCAVATOR_INITIAL_POSE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
      <Decorator ID="KeepRunningUntilFlgup" key="TERMINATE_FLG">
        <Sequence>
          <Sequence>
            <Action ID="LeafNodeZx200" model_name="zx200" record_name="initial_pose" subtask_name="subtask_zx200_change_pose"/>
            <Action ID="MongoValueWriter" input_value="true" mongo_param_name="EXCAVATOR_INITIAL_POSE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
          </Sequence>
          <ReactiveSequence>
            <RetryUntilSuccessful num_attempts="-1">
              <Sequence>
                <Action ID="BlackboardValueReaderMongo" mongo_param_name="DUMPTRUCK_AT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="DUMPTRUCK_AT_LOADING_SITE_FLG"/>
                <Action ID="BlackboardValueReaderMongo" mongo_param_name="SENSING_ARRIVAL_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="SENSING_ARRIVAL_FLG"/>
                <Action ID="ConditionalExpression" conditional_expression="DUMPTRUCK_AT_LOADING_SITE_FLG == true and SENSING_ARRIVAL_FLG == true"/>
              </Sequence>
            </RetryUntilSuccessful>
            <Sequence>
              <Action ID="MongoValueWriter" input_value="false" mongo_param_name="EXCAVATOR_INITIAL_POSE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
              <RetryUntilSuccessful num_attempts="5">
                <Delay delay_msec="1000">
                  <Action ID="LeafNodeZx200" model_name="zx200" record_name="target_excavate_pose" subtask_name="subtask_zx200_excavate_simple_plan"/>
                </Delay>
              </RetryUntilSuccessful>
              <Action ID="LeafNodeZx200" model_name="zx200" record_name="target_excavate_pose" subtask_name="subtask_zx200_excavate_simple"/>
              <Action ID="LeafNodeZx200" model_name="zx200" record_name="hold_soil_while_elevating_pose" subtask_name="subtask_zx200_change_pose"/>
              <Action ID="LeafNodeZx200" model_name="zx200" record_name="hold_soil_while_turning_pose" subtask_name="subtask_zx200_change_pose"/>
              <RetryUntilSuccessful num_attempts="5">
                <Delay delay_msec="1000">
                  <Action ID="LeafNodeZx200" model_name="zx200" record_name="target_release_pose" subtask_name="subtask_zx200_change_pose_plan"/>
                </Delay>
              </RetryUntilSuccessful>
              <Action ID="LeafNodeZx200" model_name="zx200" record_name="target_release_pose" subtask_name="subtask_zx200_change_pose"/>
              <Action ID="LeafNodeZx200" model_name="zx200" record_name="release_angle" subtask_name="subtask_zx200_release_simple"/>
            </Sequence>
          </ReactiveSequence>
          <ReactiveSequence>
            <RetryUntilSuccessful num_attempts="-1">
              <Sequence>
                <Action ID="BlackboardValueReaderMongo" mongo_param_name="DUMPTRUCK_AT_LOADING_SITE_FLG" mongo_record_name="GLOBAL_BLACKBOARD" output_port="DUMPTRUCK_AT_LOADING_SITE_FLG"/>
                <Action ID="ConditionalExpression" conditional_expression="DUMPTRUCK_AT_LOADING_SITE_FLG == true"/>
              </Sequence>
            </RetryUntilSuccessful>
            <Sequence>
              <RetryUntilSuccessful num_attempts="5">
                <Delay delay_msec="1000">
                  <Action ID="LeafNodeZx200" model_name="zx200" record_name="target_level_bed_pose" subtask_name="subtask_zx200_excavate_simple_plan"/>
                </Delay>
              </RetryUntilSuccessful>
              <Action ID="LeafNodeZx200" model_name="zx200" record_name="target_level_bed_pose" subtask_name="subtask_zx200_excavate_simple"/>
              <Action ID="LeafNodeZx200" model_name="zx200" record_name="hold_soil_while_elevating_pose" subtask_name="subtask_zx200_change_pose"/>
            </Sequence>
          </ReactiveSequence>
          <Sequence>
            <Action ID="LeafNodeZx200" model_name="zx200" record_name="initial_pose" subtask_name="subtask_zx200_change_pose"/>
            <Action ID="MongoValueWriter" input_value="true" mongo_param_name="EXCAVATOR_INITIAL_POSE_FLG" mongo_record_name="GLOBAL_BLACKBOARD"/>
          </Sequence>
          <Action ID="SetLocalBlackboard" output_key="TERMINATE_FLG" value="true"/>
        </Sequence>
      </Decorator>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="BlackboardValueReaderMongo">
      <input_port name="mongo_record_name" type="std::string" default="GLOBAL_BLACKBOARD"/>
      <input_port name="mongo_param_name" type="std::string"/>
      <input_port name="output_port" type="std::string"/>
    </Action>
    <Action ID="ConditionalExpression">
      <input_port name="conditional_expression" type="std::string"/>
    </Action>
    <Decorator ID="KeepRunningUntilFlgup">
      <input_port name="key" type="std::string"/>
    </Decorator>
    <Action ID="LeafNodeZx200">
      <input_port name="model_name" type="std::string"/>
      <inout_port name="record_name" type="std::string"/>
      <inout_port name="subtask_name" type="std::string"/>
    </Action>
    <Action ID="MongoValueWriter">
      <input_port name="input_value" type="std::string"/>
      <input_port name="mongo_record_name" type="std::string" default="GLOBAL_BLACKBOARD"/>
      <input_port name="mongo_param_name" type="std::string"/>
    </Action>
    <Action ID="SetLocalBlackboard">
      <input_port name="value" type="std::string"/>
      <inout_port name="output_key" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
