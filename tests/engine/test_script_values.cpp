// Script language, values: result types of every operator, strings and numbers, enums,
// blackboard variables ('@' root access, remapping), assignments to typed entries, and the
// messages of evaluation errors (RuntimeError "script '...': at N: problem").
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "servotree/bt/blackboard.hpp"
#include "servotree/bt/errors.hpp"
#include "servotree/bt/script.hpp"

namespace servotree::bt {
namespace {

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

class ScriptValues : public ::testing::Test {
 protected:
  ScriptValues() : enums_(std::make_shared<EnumsTable>()) {
    (*enums_)["RED"] = 1;
    (*enums_)["BLUE"] = 3;
    (*enums_)["THE_ANSWER"] = 42;
  }

  Any run(std::string_view code) {
    ScriptEnvironment env{board_, enums_};
    return parseScript(code)(env);
  }

  /// The message of the RuntimeError running `code` throws (a failed expectation if none).
  std::string runtimeError(std::string_view code) {
    try {
      run(code);
    } catch (const RuntimeError& error) {
      return error.what();
    }
    ADD_FAILURE() << "no runtime error for: " << code;
    return {};
  }

  Blackboard::Ptr board_ = Blackboard::create();
  std::shared_ptr<EnumsTable> enums_;
};

// ---- result types ---------------------------------------------------------------------------

TEST_F(ScriptValues, LiteralsKeepTheirType) {
  EXPECT_EQ(run("42").type(), typeid(std::int64_t));
  EXPECT_EQ(run("4.2").type(), typeid(double));
  EXPECT_EQ(run("'x'").type(), typeid(std::string));
  EXPECT_EQ(run("true").type(), typeid(bool));
}

TEST_F(ScriptValues, ArithmeticYieldsRealsAsInBehaviorTreeCpp) {
  const Any sum = run("1 + 2");
  EXPECT_EQ(sum.kind(), Any::Kind::Real);
  EXPECT_DOUBLE_EQ(sum.realValue(), 3.0);
  EXPECT_EQ(sum.cast<int>(), 3);  // a whole real still reads as an integer
  EXPECT_DOUBLE_EQ(run("7 / 2").realValue(), 3.5);
  EXPECT_DOUBLE_EQ(run("2 * 3").realValue(), 6.0);
  EXPECT_DOUBLE_EQ(run("2.5 - 1").realValue(), 1.5);
  EXPECT_EQ(run("-5").kind(), Any::Kind::Real);
}

TEST_F(ScriptValues, DivisionByZeroGivesInfinity) {
  EXPECT_EQ(run("1 / 0").realValue(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(run("-1 / 0").realValue(), -std::numeric_limits<double>::infinity());
}

TEST_F(ScriptValues, BitwiseOperatorsTakeWholeNumbers) {
  EXPECT_DOUBLE_EQ(run("5 & 3").realValue(), 1.0);
  EXPECT_DOUBLE_EQ(run("5 | 3").realValue(), 7.0);
  EXPECT_DOUBLE_EQ(run("5 ^ 3").realValue(), 6.0);
  EXPECT_DOUBLE_EQ(run("4.0 | 1").realValue(), 5.0);
  EXPECT_EQ(run("~0").cast<std::int64_t>(), -1);
  EXPECT_EQ(run("~5").cast<std::int64_t>(), -6);
  EXPECT_EQ(run("~5.7").cast<std::int64_t>(), -6);  // BT.CPP truncates the operand of '~'
  EXPECT_EQ(runtimeError("5 ^ 5.1"), "script '5 ^ 5.1': at 2: '^' needs integers; the right operand is the real 5.1");
  EXPECT_EQ(runtimeError("~1e300"), "script '~1e300': at 0: '~' needs an integer, not the real 1e+300");
}

TEST_F(ScriptValues, ComparisonsAndLogicYieldBools) {
  EXPECT_TRUE(run("1 < 2").isBool());
  EXPECT_TRUE(run("!1").isBool());
  EXPECT_TRUE(run("true && true").isBool());
  EXPECT_EQ(run("!1").integerValue(), 0);
  EXPECT_EQ(run("!0.0").integerValue(), 1);
  EXPECT_EQ(run("!7").integerValue(), 0);  // '!' accepts any number
}

TEST_F(ScriptValues, LogicalOperatorsTakeZeroOrOne) {
  EXPECT_EQ(run("1 && 1.0").integerValue(), 1);
  EXPECT_EQ(run("0 || 0").integerValue(), 0);
  EXPECT_EQ(runtimeError("2 && 1"),
            "script '2 && 1': at 2: '&&' needs booleans (0 or 1); the left operand is the integer 2");
  EXPECT_EQ(runtimeError("true || 'x'"),
            "script 'true || 'x'': at 5: '||' cannot combine the bool true and the string 'x'");
}

TEST_F(ScriptValues, LogicalOperatorsEvaluateBothSides) {
  // As in BT.CPP there is no short circuit: the right side runs (and may fail) anyway.
  run("t := true; t || (hit := 1) == 1");
  EXPECT_EQ(board_->get<int>("hit"), 1);
  EXPECT_EQ(runtimeError("false && missing"), "script 'false && missing': at 9: variable 'missing' does not exist");
}

TEST_F(ScriptValues, ChainedComparisonsStopAtTheFirstFalse) {
  EXPECT_EQ(run("2 < 1 < missing").integerValue(), 0);
  EXPECT_EQ(runtimeError("1 < 2 < missing"), "script '1 < 2 < missing': at 8: variable 'missing' does not exist");
}

// ---- strings --------------------------------------------------------------------------------

TEST_F(ScriptValues, PlusJoinsTwoStrings) {
  EXPECT_EQ(run("A:='hello'; B:=' '; C:='world'; A+B+C").stringValue(), "hello world");
  EXPECT_EQ(runtimeError("'a' + 1"),
            "script ''a' + 1': at 4: '+' cannot combine the string 'a' and the integer 1 (use '..' to join text and "
            "numbers)");
}

TEST_F(ScriptValues, DotDotJoinsStringsAndNumbers) {
  EXPECT_EQ(run("'a' .. 'b'").stringValue(), "ab");
  EXPECT_EQ(run("'n=' .. 3").stringValue(), "n=3");
  EXPECT_EQ(run("3 .. '=n'").stringValue(), "3=n");
  // Reals print as std::to_string does, as in BT.CPP.
  EXPECT_EQ(run("'x=' .. 1.5").stringValue(), "x=1.500000");
  EXPECT_EQ(run("'n=' .. (1 + 2)").stringValue(), "n=3.000000");
  EXPECT_EQ(run("'ok=' .. true").stringValue(), "ok=1");
  EXPECT_EQ(run("c := 0; c += 1; 'n=' .. c").stringValue(), "n=1");
  EXPECT_EQ(runtimeError("1 .. 2"),
            "script '1 .. 2': at 2: '..' needs a string on at least one side and numbers or strings on both; got the "
            "integer 1 and the integer 2");
}

TEST_F(ScriptValues, DotDotHasThePrecedenceOfPlus) {
  // 'a' .. 1 + 2 is ('a' .. 1) + 2: a string plus a number.
  EXPECT_FALSE(runtimeError("'a' .. 1 + 2").empty());
  EXPECT_EQ(run("'a' .. 2 * 3").stringValue(), "a6.000000");
}

TEST_F(ScriptValues, StringsCannotGrowWithoutBound) {
  std::string code = "s := '0123456789abcdef'";
  for (int i = 0; i < 20; ++i) code += "; s += s";
  const std::string message = runtimeError(code);
  EXPECT_NE(message.find("the resulting string would be longer than 1048576 characters"), std::string::npos)
      << message;
  EXPECT_EQ(board_->get<std::string>("s").size(), std::size_t{1} << 20);  // the last write that fitted
}

TEST_F(ScriptValues, UnaryOperatorsRejectStrings) {
  EXPECT_EQ(runtimeError("-'a'"), "script '-'a'': at 0: '-' needs a number, not the string 'a'");
  EXPECT_EQ(runtimeError("!'a'"), "script '!'a'': at 0: '!' needs a number, not the string 'a'");
}

// ---- comparisons ----------------------------------------------------------------------------

TEST_F(ScriptValues, StringsCompareLexicographically) {
  EXPECT_EQ(run("'hello' == 'hello'").integerValue(), 1);
  EXPECT_EQ(run("'hello' != 'world'").integerValue(), 1);
  EXPECT_EQ(run("'hello' < 'world'").integerValue(), 1);
  EXPECT_EQ(run("'hello' > 'world'").integerValue(), 0);
  EXPECT_EQ(run("'abc' <= 'abd'").integerValue(), 1);
}

TEST_F(ScriptValues, AStringComparedWithANumberIsReadAsANumber) {
  EXPECT_EQ(run("par1:='3'; par2:=3; par1==par2").integerValue(), 1);
  EXPECT_EQ(run("par1:='3'; par2:=4; par1!=par2").integerValue(), 1);
  EXPECT_EQ(run("'2.5' < 3").integerValue(), 1);
  EXPECT_EQ(run("'true' == 1").integerValue(), 1);
  EXPECT_EQ(run("0 == 'false'").integerValue(), 1);
  EXPECT_EQ(run("'BLUE' == BLUE").integerValue(), 1);  // enum names too
  EXPECT_EQ(runtimeError("'abc' < 1"),
            "script ''abc' < 1': at 6: cannot compare the string 'abc' with the integer 1: 'abc' is not a number");
}

TEST_F(ScriptValues, RealEqualityAllowsTheFloatEpsilon) {
  EXPECT_EQ(run("0.1 + 0.2 == 0.3").integerValue(), 1);
  EXPECT_EQ(run("1.0 == 1.00000001").integerValue(), 1);
  EXPECT_EQ(run("1.0 == 1.001").integerValue(), 0);
  EXPECT_EQ(run("3 == 3.0").integerValue(), 1);
}

TEST_F(ScriptValues, LargeIntegersCompareExactly) {
  EXPECT_EQ(run("9007199254740993 == 9007199254740992").integerValue(), 0);
  EXPECT_EQ(run("9223372036854775807 > 9223372036854775806").integerValue(), 1);
}

TEST_F(ScriptValues, OtherTypesCannotBeCompared) {
  board_->set("path", std::vector<int>{1, 2});
  EXPECT_EQ(runtimeError("path == 1"),
            "script 'path == 1': at 5: cannot compare a value of type std::vector<int> with the integer 1");
}

// ---- the ternary operator -------------------------------------------------------------------

TEST_F(ScriptValues, TernaryConditionIsANumberOrAString) {
  EXPECT_EQ(run("2 ? 'a' : 'b'").stringValue(), "a");
  EXPECT_EQ(run("0.0 ? 'a' : 'b'").stringValue(), "b");
  EXPECT_EQ(run("'x' ? 'a' : 'b'").stringValue(), "a");
  EXPECT_EQ(run("'' ? 'a' : 'b'").stringValue(), "b");
}

TEST_F(ScriptValues, TernaryEvaluatesOnlyTheChosenBranch) {
  EXPECT_EQ(run("true ? 1 : missing").integerValue(), 1);
  run("false ? (a := 1) : (b := 2)");
  EXPECT_FALSE(board_->getEntry("a"));
  EXPECT_EQ(board_->get<int>("b"), 2);
}

// ---- enums ----------------------------------------------------------------------------------

TEST_F(ScriptValues, EnumNamesAreIntegerConstants) {
  run("A:=THE_ANSWER; color1:=RED; color2:=BLUE");
  EXPECT_EQ(board_->get<int>("A"), 42);
  EXPECT_EQ(board_->get<int>("color1"), 1);
  EXPECT_EQ(board_->get<int>("color2"), 3);
  EXPECT_EQ(board_->getAny("color2").type(), typeid(std::int64_t));
  EXPECT_EQ(run("color1 == RED").integerValue(), 1);
  EXPECT_EQ(run("color1 != color2").integerValue(), 1);
  EXPECT_DOUBLE_EQ(run("BLUE + 1").realValue(), 4.0);
}

TEST_F(ScriptValues, EnumNamesWinOverVariablesOfTheSameName) {
  board_->set("RED", 10);
  EXPECT_EQ(run("RED").integerValue(), 1);
}

TEST_F(ScriptValues, AScriptWithoutEnumsReadsNamesFromTheBlackboard) {
  ScriptEnvironment env{board_, nullptr};
  board_->set("RED", 10);
  EXPECT_EQ(parseScript("RED")(env).cast<int>(), 10);
}

// ---- variables ------------------------------------------------------------------------------

TEST_F(ScriptValues, ReadingAMissingVariableIsAnError) {
  EXPECT_EQ(runtimeError("x + 1"), "script 'x + 1': at 0: variable 'x' does not exist");
  EXPECT_EQ(runtimeError("1 +  foo"), "script '1 +  foo': at 5: variable 'foo' does not exist");
}

TEST_F(ScriptValues, AVariableWithoutAValueIsAnErrorWhereItIsUsed) {
  board_->createEntry("x", TypeInfo::create<std::uint8_t>());
  EXPECT_TRUE(run("x").empty());  // reading it alone gives an empty value
  EXPECT_EQ(runtimeError("x < 0"), "script 'x < 0': at 0: variable 'x' has no value yet");
  EXPECT_EQ(runtimeError("1 + x"), "script '1 + x': at 4: variable 'x' has no value yet");
  EXPECT_EQ(runtimeError("x += 1"), "script 'x += 1': at 0: variable 'x' has no value yet");
  EXPECT_EQ(runtimeError("y := x"), "script 'y := x': at 5: variable 'x' has no value yet");
  EXPECT_EQ(runtimeError("x ? 1 : 2"), "script 'x ? 1 : 2': at 0: variable 'x' has no value yet");
  EXPECT_FALSE(board_->getEntry("y"));
}

TEST_F(ScriptValues, AScriptWithoutABlackboardCanStillCompute) {
  ScriptEnvironment env{nullptr, enums_};
  EXPECT_DOUBLE_EQ(parseScript("BLUE * 2")(env).realValue(), 6.0);
  EXPECT_THROW(parseScript("x + 1")(env), RuntimeError);
  EXPECT_THROW(parseScript("x := 1")(env), RuntimeError);
}

TEST_F(ScriptValues, AtReachesTheRootBlackboard) {
  auto child = Blackboard::create(board_);
  ScriptEnvironment env{child, enums_};
  parseScript("@goal := 5; local := @goal + 1")(env);
  EXPECT_EQ(board_->get<int>("goal"), 5);
  EXPECT_FALSE(child->getEntry("goal"));
  EXPECT_EQ(child->get<int>("local"), 6);
  EXPECT_FALSE(board_->getEntry("local"));
  EXPECT_THROW(parseScript("goal")(env), RuntimeError);  // no autoremap: not visible as 'goal'
  parseScript("@goal += 1")(env);
  EXPECT_EQ(board_->get<int>("goal"), 6);
}

TEST_F(ScriptValues, RemappedNamesWriteTheParentEntry) {
  auto child = Blackboard::create(board_);
  child->addSubtreeRemapping("target", "goal");
  board_->set("goal", 1);
  ScriptEnvironment env{child, enums_};
  parseScript("target += 2")(env);
  EXPECT_EQ(board_->get<int>("goal"), 3);
}

// ---- assignments ----------------------------------------------------------------------------

TEST_F(ScriptValues, ColonEqualsCreatesAndReturnsTheValue) {
  EXPECT_EQ(run("x := 5").integerValue(), 5);
  EXPECT_EQ(board_->getAny("x").type(), typeid(std::int64_t));
  EXPECT_DOUBLE_EQ(run("y := 1 + 1").realValue(), 2.0);
  EXPECT_EQ(board_->getAny("y").type(), typeid(double));
  EXPECT_EQ(run("s := 'text'").stringValue(), "text");
  EXPECT_EQ(board_->getKeys(), (std::vector<std::string>{"s", "x", "y"}));
}

TEST_F(ScriptValues, EqualsNeedsAnExistingVariable) {
  EXPECT_EQ(runtimeError("new_var = 69"),
            "script 'new_var = 69': at 0: variable 'new_var' does not exist (use ':=' to create it)");
  EXPECT_TRUE(board_->getKeys().empty());
  run("new_var := 1; new_var = 69");
  EXPECT_EQ(board_->get<int>("new_var"), 69);
}

TEST_F(ScriptValues, CompoundAssignmentsNeedAnExistingVariable) {
  EXPECT_EQ(runtimeError("z += 1"), "script 'z += 1': at 0: variable 'z' does not exist");
  EXPECT_EQ(runtimeError("z *= 2"), "script 'z *= 2': at 0: variable 'z' does not exist");
}

TEST_F(ScriptValues, CompoundAssignmentsKeepAnIntegerAnInteger) {
  run("c := 0; c += 1");
  EXPECT_EQ(board_->getAny("c").type(), typeid(std::int64_t));
  EXPECT_EQ(board_->get<int>("c"), 1);
  EXPECT_EQ(run("c -= 3").integerValue(), -2);
  EXPECT_EQ(run("c *= 4").integerValue(), -8);
  EXPECT_EQ(run("c /= 2").integerValue(), -4);
  EXPECT_EQ(run("c += 0.5 * 2").integerValue(), -3);
  // The reason after the last ':' comes from Any's checked conversion.
  EXPECT_PRED2(startsWith, runtimeError("c /= 2"),
               std::string("script 'c /= 2': at 2: cannot assign the real -1.5 to 'c', which holds an integer "
                           "(long): "));
  EXPECT_EQ(board_->get<int>("c"), -3);  // unchanged by the failed assignment
}

TEST_F(ScriptValues, ARealJustOutsideTheInt64RangeIsRefused) {
  // 9223372036854775807 + 0 is the real 2^63, one past the largest int64 (found by fuzzing:
  // it used to reach an undefined double-to-integer cast).
  run("x := 1");
  EXPECT_EQ(runtimeError("x = 9223372036854775807 + 0"),
            "script 'x = 9223372036854775807 + 0': at 2: cannot assign the real 9223372036854775808 to 'x', which "
            "holds an integer (long): out of the range of long");
  EXPECT_EQ(runtimeError("x = -9223372036854775807 - 1e4"),
            "script 'x = -9223372036854775807 - 1e4': at 2: cannot assign the real -9223372036854786048 to 'x', "
            "which holds an integer (long): out of the range of long");
  EXPECT_EQ(run("x = -9223372036854775807 - 1").integerValue(), INT64_MIN);
}

TEST_F(ScriptValues, CompoundAssignmentsOnReals) {
  run("d := 1.0; d /= 4");
  EXPECT_DOUBLE_EQ(board_->get<double>("d"), 0.25);
  run("d *= 2; d += 1; d -= 0.25");
  EXPECT_DOUBLE_EQ(board_->get<double>("d"), 1.25);
}

TEST_F(ScriptValues, PlusEqualsAppendsToAString) {
  run("s := 'a'; s += 'b'");
  EXPECT_EQ(board_->get<std::string>("s"), "ab");
  EXPECT_EQ(runtimeError("s -= 'b'"), "script 's -= 'b'': at 2: '-=' cannot be used with a string (only '+=' can)");
  EXPECT_EQ(runtimeError("s += 1"), "script 's += 1': at 2: '+=' needs a number in 's', which holds a string");
  run("n := 1");
  EXPECT_EQ(runtimeError("n += 'x'"),
            "script 'n += 'x'': at 2: '+=' with a string needs a string in 'n', which holds an integer (long)");
}

TEST_F(ScriptValues, AssigningKeepsTheTypeOfAnEntryOnceItHasAValue) {
  run("x := 3; A := 'hello'; b := true; d := 1.5");
  EXPECT_EQ(run("x = 4.0").type(), typeid(std::int64_t));
  EXPECT_EQ(board_->get<int>("x"), 4);
  EXPECT_EQ(run("x = '7'").integerValue(), 7);  // text is read as a number
  EXPECT_EQ(board_->getAny("x").type(), typeid(std::int64_t));
  EXPECT_EQ(run("d = 2").type(), typeid(double));
  EXPECT_EQ(run("b = 0").type(), typeid(bool));
  EXPECT_EQ(run("b = !b").integerValue(), 1);
  EXPECT_EQ(run("A = 'world'").stringValue(), "world");
  EXPECT_EQ(run("x := 5").integerValue(), 5);  // ':=' on an existing entry assigns it

  EXPECT_PRED2(startsWith, runtimeError("x = 2.5"),
               std::string("script 'x = 2.5': at 2: cannot assign the real 2.5 to 'x', which holds an integer "
                           "(long): "));
  EXPECT_EQ(runtimeError("x = A"),
            "script 'x = A': at 2: cannot assign the string 'world' to 'x', which holds an integer (long): 'world' "
            "is not a number");
  EXPECT_EQ(runtimeError("x='msg'"),
            "script 'x='msg'': at 1: cannot assign the string 'msg' to 'x', which holds an integer (long): 'msg' is "
            "not a number");
  EXPECT_EQ(runtimeError("A=1.0"), "script 'A=1.0': at 1: cannot assign the real 1 to 'A', which holds a string");
  EXPECT_PRED2(startsWith, runtimeError("b = 2"),
               std::string("script 'b = 2': at 2: cannot assign the integer 2 to 'b', which holds a bool: "));
  EXPECT_EQ(board_->get<int>("x"), 5);
  EXPECT_EQ(board_->get<std::string>("A"), "world");
}

TEST_F(ScriptValues, AssigningToAnEntryDeclaredWithATypeConvertsToThatType) {
  board_->createEntry("speed", TypeInfo::create<double>());
  EXPECT_EQ(run("speed := 1").type(), typeid(double));
  EXPECT_DOUBLE_EQ(board_->get<double>("speed"), 1.0);

  board_->set<int>("count", 5);
  EXPECT_EQ(run("count = '12'").type(), typeid(int));
  EXPECT_EQ(run("count += 1").cast<int>(), 13);
  EXPECT_EQ(board_->getAny("count").type(), typeid(int));
  EXPECT_PRED2(startsWith, runtimeError("count = 2.5"),
               std::string("script 'count = 2.5': at 6: cannot assign to 'count': "));
  EXPECT_EQ(board_->get<int>("count"), 13);

  board_->createEntry("level", TypeInfo::create<std::uint8_t>());
  EXPECT_EQ(run("level := 200").type(), typeid(std::uint8_t));
  EXPECT_THROW(run("level := 300"), RuntimeError);
  EXPECT_THROW(run("level := 0 - 1"), RuntimeError);
  EXPECT_EQ(board_->get<int>("level"), 200);
}

TEST_F(ScriptValues, ANumberAssignedToAnEmptyStringPortEntryIsStoredAsText) {
  // As a Switch's InputPort<std::string>("variable") declares its entry before any script runs.
  board_->createEntry("mode", TypeInfo::create<std::string>());
  EXPECT_EQ(run("mode := 42").stringValue(), "42");
  EXPECT_EQ(board_->getAny("mode").type(), typeid(std::string));
  board_->createEntry("ratio", TypeInfo::create<std::string>());
  EXPECT_EQ(run("ratio := 1.5").stringValue(), "1.500000");  // the text BT.CPP's readers get
  // Once it holds a string, a number is refused, as in BT.CPP.
  EXPECT_THROW(run("mode = 7"), RuntimeError);
  EXPECT_EQ(run("mode = 'seven'").stringValue(), "seven");
}

TEST_F(ScriptValues, AValueOfAnotherTypeCannotBeAssignedOrComputed) {
  board_->set("path", std::vector<int>{1, 2});
  EXPECT_THROW(run("path = 3"), RuntimeError);
  EXPECT_THROW(run("path + 1"), RuntimeError);
  EXPECT_THROW(run("path ? 1 : 2"), RuntimeError);
  EXPECT_THROW(run("-path"), RuntimeError);
  EXPECT_THROW(run("path += 1"), RuntimeError);
  EXPECT_NO_THROW(run("copy := path"));
  EXPECT_EQ(board_->getAny("copy").castPtr<std::vector<int>>()->size(), 2u);
}

TEST_F(ScriptValues, AFailedAssignmentCreatesNothing) {
  EXPECT_THROW(run("x := missing + 1"), RuntimeError);
  EXPECT_FALSE(board_->getEntry("x"));
}

TEST_F(ScriptValues, AParsedScriptRunsManyTimes) {
  const ScriptFunction increment = parseScript("counter += 1");
  const ScriptFunction copy = increment;
  run("counter := 0");
  ScriptEnvironment env{board_, enums_};
  for (int i = 0; i < 3; ++i) increment(env);
  copy(env);
  EXPECT_EQ(board_->get<int>("counter"), 4);
}

TEST_F(ScriptValues, EvaluationErrorsAreRuntimeErrorsEvenWhenTheBlackboardRefuses) {
  // The blackboard throws LogicError for a value its typed entry cannot take.
  board_->set<int>("count", 1);
  EXPECT_PRED2(startsWith, runtimeError("count = 'lots'"),
               std::string("script 'count = 'lots'': at 6: cannot assign to 'count': "));
}

}  // namespace
}  // namespace servotree::bt
