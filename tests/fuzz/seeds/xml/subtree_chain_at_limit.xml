<root BTCPP_format="4" main_tree_to_execute="T0">
<<<REPEAT 499>>><BehaviorTree ID="T$i"><Sequence><SubTree ID="T$j"/></Sequence></BehaviorTree>
<<<END>>><BehaviorTree ID="T499"><AlwaysSuccess/></BehaviorTree>
</root>
