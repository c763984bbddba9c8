<root BTCPP_format="4" main_tree_to_execute="T0">
<<<REPEAT 1200>>><BehaviorTree ID="T$i"><SubTree ID="T$j"/></BehaviorTree>
<<<END>>><BehaviorTree ID="T1200"><AlwaysSuccess/></BehaviorTree>
</root>
