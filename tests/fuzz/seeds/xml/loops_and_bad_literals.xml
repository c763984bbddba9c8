<root BTCPP_format="4">
<BehaviorTree ID="Main"><Sequence><LoopInt queue="1;2;3" value="{v}"><Script code="s := v .. 'ÿ'"/></LoopInt><RunOnce then_skip="perhaps"><AlwaysSuccess/></RunOnce></Sequence></BehaviorTree>
</root>
