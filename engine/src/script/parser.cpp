// Recursive-descent (precedence climbing) parser of the script language.
// Precedence, loosest first, as in BehaviorTree.CPP 4.x's current parser:
//   := = += -= *= /=   (right to left; the left side must be a variable)
//   ?:                 (the middle is any expression; nests to the right)
//   ||
//   &&
//   == != < <= > >=    (chained: a < b < c means a < b and b < c)
//   | ^
//   &
//   + - ..
//   * /
//   - ~ !              (prefix)
// Statements are separated by ';' (empty statements are allowed); the value of a script is
// the value of its last statement.
#include "script/parser.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "script/lexer.hpp"
#include "servotree/bt/errors.hpp"

namespace servotree::bt::script {
namespace {

constexpr int kAssignmentPower = 2;
constexpr int kTernaryPower = 4;
constexpr int kComparisonPower = 10;
constexpr int kPrefixPower = 20;

/// Binding power of `kind` as an infix operator, or -1 if it is not one.
int infixPower(TokenKind kind) {
  switch (kind) {
    case TokenKind::ColonEqual:
    case TokenKind::Equal:
    case TokenKind::PlusEqual:
    case TokenKind::MinusEqual:
    case TokenKind::StarEqual:
    case TokenKind::SlashEqual: return kAssignmentPower;
    case TokenKind::Question: return kTernaryPower;
    case TokenKind::PipePipe: return 6;
    case TokenKind::AmpAmp: return 8;
    case TokenKind::EqualEqual:
    case TokenKind::BangEqual:
    case TokenKind::Less:
    case TokenKind::LessEqual:
    case TokenKind::Greater:
    case TokenKind::GreaterEqual: return kComparisonPower;
    case TokenKind::Pipe:
    case TokenKind::Caret: return 12;
    case TokenKind::Amp: return 14;
    case TokenKind::Plus:
    case TokenKind::Minus:
    case TokenKind::DotDot: return 16;
    case TokenKind::Star:
    case TokenKind::Slash: return 18;
    default: return -1;
  }
}

Op binaryOp(TokenKind kind) {
  switch (kind) {
    case TokenKind::Plus: return Op::Add;
    case TokenKind::Minus: return Op::Subtract;
    case TokenKind::Star: return Op::Multiply;
    case TokenKind::Slash: return Op::Divide;
    case TokenKind::DotDot: return Op::Concat;
    case TokenKind::Amp: return Op::BitAnd;
    case TokenKind::Pipe: return Op::BitOr;
    case TokenKind::Caret: return Op::BitXor;
    case TokenKind::AmpAmp: return Op::And;
    case TokenKind::PipePipe: return Op::Or;
    case TokenKind::EqualEqual: return Op::Equal;
    case TokenKind::BangEqual: return Op::NotEqual;
    case TokenKind::Less: return Op::Less;
    case TokenKind::LessEqual: return Op::LessEqual;
    case TokenKind::Greater: return Op::Greater;
    case TokenKind::GreaterEqual: return Op::GreaterEqual;
    case TokenKind::ColonEqual: return Op::Create;
    case TokenKind::Equal: return Op::Assign;
    case TokenKind::PlusEqual: return Op::AddAssign;
    case TokenKind::MinusEqual: return Op::SubtractAssign;
    case TokenKind::StarEqual: return Op::MultiplyAssign;
    case TokenKind::SlashEqual: return Op::DivideAssign;
    default: return Op::None;
  }
}

bool isComparison(TokenKind kind) { return infixPower(kind) == kComparisonPower; }
bool isAssignment(TokenKind kind) { return infixPower(kind) == kAssignmentPower; }

/// True if a token of this kind can begin an expression.
bool startsExpression(TokenKind kind) {
  switch (kind) {
    case TokenKind::Integer:
    case TokenKind::Real:
    case TokenKind::String:
    case TokenKind::Identifier:
    case TokenKind::True:
    case TokenKind::False:
    case TokenKind::Minus:
    case TokenKind::Tilde:
    case TokenKind::Bang:
    case TokenKind::LeftParen: return true;
    default: return false;
  }
}

/// A token as an error message names it: "')'", "'x'", "'42'", "string 'abc'", "the end ...".
std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::Integer:
    case TokenKind::Real:
    case TokenKind::Identifier: return "'" + std::string(token.text) + "'";
    case TokenKind::String: {
      std::string text(token.text.substr(0, 20));
      if (token.text.size() > 20) text += "...";
      return "string '" + text + "'";
    }
    default: return std::string(spell(token.kind));
  }
}

class Parser {
 public:
  explicit Parser(std::string_view code) : code_(code), tokens_(tokenize(code)) {}

  std::shared_ptr<const Program> run() {
    auto program = std::make_shared<Program>();
    program->text = std::string(code_);
    skipSemicolons();
    while (peek().kind != TokenKind::End) {
      program->statements.push_back(expression(0, nullptr));
      const Token& after = peek();
      if (after.kind == TokenKind::Semicolon) {
        skipSemicolons();
      } else if (after.kind != TokenKind::End) {
        if (startsExpression(after.kind))
          fail(after.position, "expected ';' between statements, found " + describe(after));
        fail(after.position, "unexpected " + describe(after));
      }
    }
    if (program->statements.empty()) fail(0, "the script is empty");
    return program;
  }

 private:
  [[noreturn]] void fail(std::size_t position, const std::string& problem) const {
    throw ScriptError(std::string(code_), position, problem);
  }

  const Token& peek() const { return tokens_[current_]; }
  const Token& advance() {
    const Token& token = tokens_[current_];
    if (token.kind != TokenKind::End) ++current_;
    return token;
  }
  void skipSemicolons() {
    while (peek().kind == TokenKind::Semicolon) advance();
  }

  /// Sets the node's depth from its children; too deep a tree is an error, because
  /// evaluating and destroying it recurse once per level.
  std::unique_ptr<Node> finish(std::unique_ptr<Node> node) const {
    std::size_t deepest = 0;
    for (const auto& child : node->children) deepest = std::max(deepest, child->depth);
    node->depth = deepest + 1;
    // An infix expression starts where its left operand does.
    if (node->kind == NodeKind::Binary || node->kind == NodeKind::Comparison || node->kind == NodeKind::Ternary)
      node->start = node->children.front()->start;
    if (node->depth > kMaxDepth)
      fail(node->position, "the expression is nested too deeply (more than " + std::to_string(kMaxDepth) +
                               " levels)");
    return node;
  }

  static std::unique_ptr<Node> makeNode(NodeKind kind, Op op, std::size_t position) {
    auto node = std::make_unique<Node>();
    node->kind = kind;
    node->op = op;
    node->position = position;
    node->start = position;
    return node;
  }

  /// An expression whose operators all bind at least as tightly as `min_power`.
  /// `after` is the token that called for it, for the "expected an expression" message.
  std::unique_ptr<Node> expression(int min_power, const Token* after) {
    // Parentheses and prefix operators recurse here without making deeper nodes at once,
    // so the nesting is limited separately.
    struct Nesting {
      std::size_t& level;
      explicit Nesting(std::size_t& l) : level(++l) {}
      ~Nesting() { --level; }
    } nesting(nesting_);
    if (nesting_ > kMaxDepth)
      fail(peek().position, "the expression is nested too deeply (more than " + std::to_string(kMaxDepth) +
                                " levels)");

    std::unique_ptr<Node> left = prefix(after);
    while (true) {
      const Token& op = peek();
      const int power = infixPower(op.kind);
      if (power < 0 || power < min_power) break;
      if (isAssignment(op.kind)) return assignment(std::move(left));
      if (op.kind == TokenKind::Question) return ternary(std::move(left));
      if (isComparison(op.kind)) {
        left = comparison(std::move(left));
        continue;
      }
      advance();
      auto node = makeNode(NodeKind::Binary, binaryOp(op.kind), op.position);
      node->children.push_back(std::move(left));
      node->children.push_back(expression(power + 1, &op));  // +1: left to right
      left = finish(std::move(node));
    }
    return left;
  }

  std::unique_ptr<Node> prefix(const Token* after) {
    const Token& token = peek();
    switch (token.kind) {
      case TokenKind::Integer:
      case TokenKind::Real:
      case TokenKind::String:
      case TokenKind::True:
      case TokenKind::False: {
        advance();
        auto node = makeNode(NodeKind::Literal, Op::None, token.position);
        if (token.kind == TokenKind::Integer) node->value = Any(token.integer);
        else if (token.kind == TokenKind::Real) node->value = Any(token.real);
        else if (token.kind == TokenKind::String) node->value = Any(std::string(token.text));
        else node->value = Any(token.kind == TokenKind::True);
        return node;
      }
      case TokenKind::Identifier: {
        advance();
        auto node = makeNode(NodeKind::Name, Op::None, token.position);
        node->name = std::string(token.text);
        return node;
      }
      case TokenKind::Minus:
      case TokenKind::Tilde:
      case TokenKind::Bang: {
        advance();
        const Op op = token.kind == TokenKind::Minus   ? Op::Negate
                      : token.kind == TokenKind::Tilde ? Op::Complement
                                                       : Op::Not;
        auto node = makeNode(NodeKind::Unary, op, token.position);
        node->children.push_back(expression(kPrefixPower, &token));
        return finish(std::move(node));
      }
      case TokenKind::LeftParen: {
        advance();
        auto inner = expression(0, &token);
        const Token& close = peek();
        if (close.kind != TokenKind::RightParen)
          fail(close.position, "expected ')' to close the '(' at " + std::to_string(token.position) +
                                   ", found " + describe(close));
        advance();
        return inner;
      }
      default: break;
    }
    if (after)
      fail(token.position, "expected an expression after " + std::string(spell(after->kind)) +
                               (token.kind == TokenKind::End ? "" : ", found " + describe(token)));
    fail(token.position, "expected an expression, found " + describe(token));
  }

  std::unique_ptr<Node> assignment(std::unique_ptr<Node> target) {
    const Token& op = advance();
    if (target->kind != NodeKind::Name)
      fail(target->start, "the left side of " + std::string(spell(op.kind)) + " must be a variable name");
    auto node = makeNode(NodeKind::Assignment, binaryOp(op.kind), op.position);
    node->name = std::move(target->name);
    node->name_position = target->position;
    node->start = target->start;
    node->children.push_back(expression(0, &op));  // right to left: a := b := 1
    return finish(std::move(node));
  }

  std::unique_ptr<Node> ternary(std::unique_ptr<Node> condition) {
    const Token& question = advance();
    auto node = makeNode(NodeKind::Ternary, Op::None, question.position);
    node->children.push_back(std::move(condition));
    node->children.push_back(expression(0, &question));
    const Token& colon = peek();
    if (colon.kind != TokenKind::Colon)
      fail(colon.position, "expected ':' of the '?' at " + std::to_string(question.position) + ", found " +
                               describe(colon));
    advance();
    // Same power as '?' itself: a ? b : c ? d : e nests to the right.
    node->children.push_back(expression(kTernaryPower, &colon));
    return finish(std::move(node));
  }

  std::unique_ptr<Node> comparison(std::unique_ptr<Node> first) {
    auto node = makeNode(NodeKind::Comparison, Op::None, peek().position);
    node->children.push_back(std::move(first));
    while (isComparison(peek().kind)) {
      const Token& op = advance();
      node->comparisons.emplace_back(binaryOp(op.kind), op.position);
      node->children.push_back(expression(kComparisonPower + 1, &op));
    }
    return finish(std::move(node));
  }

  std::string_view code_;
  std::vector<Token> tokens_;
  std::size_t current_ = 0;
  std::size_t nesting_ = 0;
};

}  // namespace

const char* spell(Op op) {
  switch (op) {
    case Op::None: return "";
    case Op::Negate: return "-";
    case Op::Complement: return "~";
    case Op::Not: return "!";
    case Op::Add: return "+";
    case Op::Subtract: return "-";
    case Op::Multiply: return "*";
    case Op::Divide: return "/";
    case Op::Concat: return "..";
    case Op::BitAnd: return "&";
    case Op::BitOr: return "|";
    case Op::BitXor: return "^";
    case Op::And: return "&&";
    case Op::Or: return "||";
    case Op::Equal: return "==";
    case Op::NotEqual: return "!=";
    case Op::Less: return "<";
    case Op::LessEqual: return "<=";
    case Op::Greater: return ">";
    case Op::GreaterEqual: return ">=";
    case Op::Create: return ":=";
    case Op::Assign: return "=";
    case Op::AddAssign: return "+=";
    case Op::SubtractAssign: return "-=";
    case Op::MultiplyAssign: return "*=";
    case Op::DivideAssign: return "/=";
  }
  return "";
}

std::shared_ptr<const Program> parse(std::string_view code) { return Parser(code).run(); }

}  // namespace servotree::bt::script
