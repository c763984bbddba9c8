<root BTCPP_format="4" main_tree_to_execute="Main">
<include path="1.xml"/><include path="1.xml"/>
<BehaviorTree ID="Main"><SubTree ID="Leaf" n="3"/></BehaviorTree>
</root>
=====
<root BTCPP_format="4"><include path="2.xml"/><include path="2.xml"/></root>
=====
<root BTCPP_format="4"><BehaviorTree ID="Leaf"><Script code="x := n * 2"/></BehaviorTree></root>
