// Script language, syntax: tokens, precedence, statements, and parse errors with exact
// 0-based positions (ScriptError). Values and the blackboard: test_script_values.cpp.
#include <gtest/gtest.h>

#include <string>

#include "servotree/bt/blackboard.hpp"
#include "servotree/bt/errors.hpp"
#include "servotree/bt/script.hpp"

namespace servotree::bt {
namespace {

/// Parses and runs `code` against a fresh blackboard.
Any run(std::string_view code, Blackboard::Ptr board = Blackboard::create()) {
  ScriptEnvironment env{std::move(board), nullptr};
  return parseScript(code)(env);
}

double real(std::string_view code) {
  const Any value = run(code);
  EXPECT_EQ(value.kind(), Any::Kind::Real) << code;
  return value.realValue();
}

bool truth(std::string_view code) {
  const Any value = run(code);
  EXPECT_TRUE(value.isBool()) << code;
  return value.integerValue() != 0;
}

/// The ScriptError parseScript throws for `code` (a failed expectation if none).
ScriptError parseError(std::string_view code) {
  try {
    parseScript(code);
  } catch (const ScriptError& error) {
    return error;
  }
  ADD_FAILURE() << "no parse error for: " << code;
  return ScriptError(std::string(code), 0, "");
}

// ---- literals -------------------------------------------------------------------------

TEST(ScriptSyntax, IntegerLiteralsAreDecimalOrHex) {
  EXPECT_EQ(run("628").integerValue(), 628);
  EXPECT_EQ(run("0x100").integerValue(), 256);
  EXPECT_EQ(run("0X1f").integerValue(), 31);
  EXPECT_EQ(run("9223372036854775807").integerValue(), INT64_MAX);
  EXPECT_TRUE(run("42").isIntegral());
}

TEST(ScriptSyntax, RealLiteralsHaveAFractionOrAnExponent) {
  EXPECT_DOUBLE_EQ(real("3.14"), 3.14);
  EXPECT_DOUBLE_EQ(real("3.14e2"), 314.0);
  EXPECT_DOUBLE_EQ(real("3.14e-2"), 0.0314);
  EXPECT_DOUBLE_EQ(real("3e2"), 300.0);
  EXPECT_DOUBLE_EQ(real("2E-3"), 0.002);
  EXPECT_DOUBLE_EQ(real("1e+3"), 1000.0);
}

TEST(ScriptSyntax, NegativeLiteralsAreNegatedNumbers) {
  // As in BT.CPP, '-' is an operator, and operators yield reals.
  EXPECT_DOUBLE_EQ(real("-628"), -628.0);
  EXPECT_DOUBLE_EQ(real("-3.14"), -3.14);
  EXPECT_DOUBLE_EQ(real("10 + -3"), 7.0);
  EXPECT_DOUBLE_EQ(real("- - 4"), 4.0);
}

TEST(ScriptSyntax, StringsAreSingleOrDoubleQuotedWithoutEscapes) {
  EXPECT_EQ(run("'hello world '").stringValue(), "hello world ");
  EXPECT_EQ(run("\"it's\"").stringValue(), "it's");
  EXPECT_EQ(run("'say \"hi\"'").stringValue(), "say \"hi\"");
  EXPECT_EQ(run("''").stringValue(), "");
  EXPECT_EQ(run("'a;b'").stringValue(), "a;b");  // ';' inside a string does not end a statement
}

TEST(ScriptSyntax, TrueAndFalseAreBools) {
  EXPECT_TRUE(truth("true"));
  EXPECT_FALSE(truth("false"));
  EXPECT_EQ(run("true").cast<int>(), 1);
}

TEST(ScriptSyntax, TwoDotsAfterAnIntegerAreTheConcatenationOperator) {
  auto board = Blackboard::create();
  EXPECT_EQ(run("A:='65'; B:='66'; A..B", board).stringValue(), "6566");
  EXPECT_EQ(run("'n' .. 65..66").stringValue(), "n6566");
  EXPECT_TRUE(validateScript("65..66"));
}

TEST(ScriptSyntax, WhitespaceAndNewlinesSeparateTokens) {
  auto board = Blackboard::create();
  run("A:=5;\nB:=6\r\n;\tC :=\n 7", board);
  EXPECT_EQ(board->get<int>("A"), 5);
  EXPECT_EQ(board->get<int>("B"), 6);
  EXPECT_EQ(board->get<int>("C"), 7);
}

TEST(ScriptSyntax, NamesMayStartWithAnAtOrAnUnderscore) {
  auto board = Blackboard::create();
  run("_private := 1; name_2 := 2; @root_key := 3", board);
  EXPECT_EQ(board->get<int>("_private"), 1);
  EXPECT_EQ(board->get<int>("name_2"), 2);
  EXPECT_EQ(board->get<int>("root_key"), 3);
}

// ---- statements ---------------------------------------------------------------------------

TEST(ScriptSyntax, TheValueOfAScriptIsItsLastStatement) {
  EXPECT_DOUBLE_EQ(real("a:=10; b:=20; a+b"), 30.0);
  EXPECT_EQ(run("1; 2; 'three'").stringValue(), "three");
}

TEST(ScriptSyntax, EmptyStatementsAreAllowed) {
  auto board = Blackboard::create();
  run(";; a:=1;;; b:=2;;", board);
  EXPECT_EQ(board->get<int>("a"), 1);
  EXPECT_EQ(board->get<int>("b"), 2);
}

TEST(ScriptSyntax, StatementsNeedASemicolonBetweenThem) {
  const ScriptError error = parseError("a := 1 b := 2");
  EXPECT_EQ(error.position(), 7u);
  EXPECT_EQ(error.problem(), "expected ';' between statements, found 'b'");
}

TEST(ScriptSyntax, AnEmptyScriptIsAnError) {
  for (const char* code : {"", "   ", "\t\n\r", ";", " ; ;"}) {
    const ScriptError error = parseError(code);
    EXPECT_EQ(error.position(), 0u) << code;
    EXPECT_EQ(error.problem(), "the script is empty") << code;
  }
}

// ---- precedence and associativity ------------------------------------------------------------

TEST(ScriptSyntax, MultiplicationBindsTighterThanAddition) {
  EXPECT_DOUBLE_EQ(real("2 + 3 * 4"), 14.0);
  EXPECT_DOUBLE_EQ(real("2 * 3 + 4"), 10.0);
  EXPECT_DOUBLE_EQ(real("2 + 3 * 4 - 1"), 13.0);
  EXPECT_DOUBLE_EQ(real("(2 + 3) * 4"), 20.0);
  EXPECT_DOUBLE_EQ(real("2 * (3 + 4)"), 14.0);
}

TEST(ScriptSyntax, ArithmeticIsLeftAssociative) {
  EXPECT_DOUBLE_EQ(real("5 - 2 + 1"), 4.0);
  EXPECT_DOUBLE_EQ(real("10 - 3 - 2"), 5.0);
  EXPECT_DOUBLE_EQ(real("12 / 3 / 2"), 2.0);
  EXPECT_DOUBLE_EQ(real("12 / 3 * 2"), 8.0);
}

TEST(ScriptSyntax, UnaryOperatorsBindTighterThanAnyBinaryOperator) {
  EXPECT_DOUBLE_EQ(real("-2 * 3"), -6.0);
  EXPECT_DOUBLE_EQ(real("-(2 + 3)"), -5.0);
  EXPECT_DOUBLE_EQ(real("~1 & 7"), 6.0);  // (~1) & 7
  EXPECT_TRUE(truth("!0 == 1"));          // (!0) == 1
  EXPECT_TRUE(truth("!!true"));
}

TEST(ScriptSyntax, BitwiseOperatorsBindLooserThanArithmetic) {
  EXPECT_DOUBLE_EQ(real("6 | 3 & 5"), 7.0);   // 6 | (3 & 5)
  EXPECT_DOUBLE_EQ(real("1 + 2 & 3"), 3.0);   // (1 + 2) & 3
  EXPECT_DOUBLE_EQ(real("5 ^ 1 | 2"), 6.0);   // (5 ^ 1) | 2: same level, left to right
  EXPECT_DOUBLE_EQ(real("2 | 1 * 4"), 6.0);   // 2 | (1 * 4)
}

TEST(ScriptSyntax, ConcatenationSharesThePrecedenceOfPlus) {
  EXPECT_TRUE(truth("'a' .. 'b' == 'ab'"));
  EXPECT_EQ(run("1 + 2 .. 'x'").stringValue(), "3.000000x");  // (1 + 2) .. 'x'
  EXPECT_EQ(run("'x' .. 2 * 3").stringValue(), "x6.000000");  // 'x' .. (2 * 3)
}

TEST(ScriptSyntax, ComparisonsBindLooserThanArithmeticAndBitwise) {
  EXPECT_TRUE(truth("1 + 2 == 3"));
  EXPECT_TRUE(truth("3 == 1 + 2"));
  EXPECT_TRUE(truth("6 & 3 == 2"));  // (6 & 3) == 2
}

TEST(ScriptSyntax, AndBindsTighterThanOr) {
  EXPECT_TRUE(truth("false || true && true"));
  EXPECT_TRUE(truth("true || false && false"));  // true || (false && false)
  EXPECT_TRUE(truth("false && true || true"));
  EXPECT_FALSE(truth("(true || false) && false"));
}

TEST(ScriptSyntax, LogicalOperatorsBindLooserThanComparisons) {
  EXPECT_TRUE(truth("1 < 2 && 2 < 3"));
  EXPECT_FALSE(truth("3 == 2 && 3 == 3"));
  EXPECT_TRUE(truth("3 == 2 || 3 == 3"));
}

TEST(ScriptSyntax, ComparisonsChain) {
  EXPECT_TRUE(truth("1 < 2 < 3"));
  EXPECT_TRUE(truth("3 > 2 > 1"));
  EXPECT_FALSE(truth("1 < 2 > 3"));
  EXPECT_TRUE(truth("1 < 3 > 2"));
  EXPECT_TRUE(truth("5 == 5 == 5"));
  EXPECT_TRUE(truth("5 == 5 != 3"));
  EXPECT_TRUE(truth("1 <= 1 <= 3"));
  EXPECT_TRUE(truth("3 >= 3 >= 1"));
  // a < b == c compares b with c, not (a < b) with c.
  EXPECT_FALSE(truth("1 < 2 == 1"));
}

TEST(ScriptSyntax, TheTernaryOperatorNestsToTheRight) {
  EXPECT_EQ(run("true ? 1 : 2").integerValue(), 1);
  EXPECT_EQ(run("false ? 1 : 2").integerValue(), 2);
  EXPECT_EQ(run("false ? 1 : true ? 2 : 3").integerValue(), 2);
  EXPECT_EQ(run("false ? 1 : false ? 2 : 3").integerValue(), 3);
  EXPECT_DOUBLE_EQ(real("true ? 2 + 3 : 10"), 5.0);
  EXPECT_DOUBLE_EQ(real("false ? 10 : 2 + 3"), 5.0);
  EXPECT_EQ(run("3 > 2 ? 'yes' : 'no'").stringValue(), "yes");
  EXPECT_EQ(run("true ? false ? 'a' : 'b' : 'c'").stringValue(), "b");
  EXPECT_EQ(run("false || true ? 'a' : 'b'").stringValue(), "a");
}

TEST(ScriptSyntax, AssignmentIsLoosestAndRightAssociative) {
  auto board = Blackboard::create();
  run("a := b := 3", board);
  EXPECT_EQ(board->get<int>("a"), 3);
  EXPECT_EQ(board->get<int>("b"), 3);
  run("c := 1 < 2 ? 'lt' : 'ge'", board);
  EXPECT_EQ(board->get<std::string>("c"), "lt");
  run("d := true || false && false", board);
  EXPECT_TRUE(board->get<bool>("d"));
}

TEST(ScriptSyntax, AParenthesisedNameCanBeAssigned) {
  auto board = Blackboard::create();
  run("(x) := 4", board);
  EXPECT_EQ(board->get<int>("x"), 4);
}

TEST(ScriptSyntax, DeepButReasonableNestingParses) {
  std::string code = std::string(200, '(') + "1" + std::string(200, ')');
  EXPECT_EQ(run(code).integerValue(), 1);
}

TEST(ScriptSyntax, TooDeepNestingIsAnErrorNotACrash) {
  const std::string parens = std::string(20000, '(') + "1" + std::string(20000, ')');
  const ScriptError nested = parseError(parens);
  EXPECT_EQ(nested.position(), 256u);
  EXPECT_EQ(nested.problem(), "the expression is nested too deeply (more than 256 levels)");

  EXPECT_FALSE(validateScript(std::string(20000, '-') + "1"));
  EXPECT_FALSE(validateScript(std::string(20000, '!') + "1"));

  // A long chain is a deep left-leaning tree even without parentheses.
  std::string sum = "1";
  for (int i = 0; i < 20000; ++i) sum += "+1";
  EXPECT_EQ(parseError(sum).problem(), "the expression is nested too deeply (more than 256 levels)");

  std::string chain = "a";
  for (int i = 0; i < 20000; ++i) chain += ":=a";
  EXPECT_FALSE(validateScript(chain));
}

// ---- parse errors -----------------------------------------------------------------------------

struct ParseErrorCase {
  const char* code;
  std::size_t position;
  const char* problem;
};

TEST(ScriptSyntax, ParseErrorsNameThePositionAndTheProblem) {
  const ParseErrorCase cases[] = {
      {"x + ", 4, "expected an expression after '+'"},
      {"x + )", 4, "expected an expression after '+', found ')'"},
      {"x * * 2", 4, "expected an expression after '*', found '*'"},
      {"a = = 1", 4, "expected an expression after '=', found '='"},
      {"a := ", 5, "expected an expression after ':='"},
      {"!", 1, "expected an expression after '!'"},
      {"1 <", 3, "expected an expression after '<'"},
      {"1 ? : 2", 4, "expected an expression after '?', found ':'"},
      {")", 0, "expected an expression, found ')'"},
      {"a; := 2", 3, "expected an expression, found ':='"},
      {"'abc", 0, "unterminated string (no closing ')"},
      {"a := 'abc", 5, "unterminated string (no closing ')"},
      {"a := \"abc", 5, "unterminated string (no closing \")"},
      {"a $ b", 2, "unknown character '$'"},
      {"a := 1 # comment", 7, "unknown character '#'"},
      {"x := \xC3\xA9", 5, "unknown character '\\xC3'"},
      {"a . b", 2, "unexpected '.' (the string concatenation operator is '..')"},
      {"(1 + 2", 6, "expected ')' to close the '(' at 0, found the end of the script"},
      {"((1) 2)", 5, "expected ')' to close the '(' at 0, found '2'"},
      {"1 ? 2", 5, "expected ':' of the '?' at 2, found the end of the script"},
      {"1 := 2", 0, "the left side of ':=' must be a variable name"},
      {"a + b = 1", 0, "the left side of '=' must be a variable name"},
      {"-a += 1", 0, "the left side of '+=' must be a variable name"},
      {"'a' = 'b'", 0, "the left side of '=' must be a variable name"},
      {"a := 1)", 6, "unexpected ')'"},
      {"a := 1 2", 7, "expected ';' between statements, found '2'"},
      {"@", 0, "expected a variable name after '@'"},
      {"x := @ + 1", 5, "expected a variable name after '@'"},
      {"65.", 0, "invalid number '65.': expected digits after '.'"},
      {"x + 65.x", 4, "invalid number '65.x': expected digits after '.'"},
      {"3foo", 0, "invalid number '3foo'"},
      {"65.43foo", 0, "invalid number '65.43foo'"},
      {"1.5.2", 0, "invalid number '1.5.2'"},
      {"3e", 0, "invalid number '3e': expected digits in the exponent"},
      {"3e+", 0, "invalid number '3e+': expected digits in the exponent"},
      {"0x", 0, "invalid number '0x': expected hexadecimal digits after '0x'"},
      {"0xG", 0, "invalid number '0xG': expected hexadecimal digits after '0x'"},
      {"0X100g", 0, "invalid number '0X100g'"},
      {"0X100.", 0, "invalid number '0X100.'"},
      {"99999999999999999999", 0, "integer '99999999999999999999' is out of range (64-bit signed)"},
      {"0x8000000000000000", 0, "integer '0x8000000000000000' is out of range (64-bit signed)"},
      {"1e999", 0, "real number '1e999' is out of range"},
  };
  for (const auto& c : cases) {
    const ScriptError error = parseError(c.code);
    EXPECT_EQ(error.position(), c.position) << c.code;
    EXPECT_EQ(error.problem(), c.problem) << c.code;
    EXPECT_EQ(error.script(), c.code);
  }
}

TEST(ScriptSyntax, ParseErrorMessageNamesScriptPositionAndProblem) {
  EXPECT_STREQ(parseError("x + ").what(), "script 'x + ': at 4: expected an expression after '+'");
}

TEST(ScriptSyntax, ValidateScriptReportsTheSameErrorWithoutThrowing) {
  EXPECT_TRUE(validateScript("a := 1; a += 2; a > 2 ? 'big' : 'small'"));
  const Result result = validateScript("a := (1");
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error(), "script 'a := (1': at 7: expected ')' to close the '(' at 5, found the end of the script");
  // Unknown variables are found only when the script runs.
  EXPECT_TRUE(validateScript("does_not_exist + 1"));
}

}  // namespace
}  // namespace servotree::bt
