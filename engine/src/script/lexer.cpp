// Lexer of the script language. Number rules follow BehaviorTree.CPP: "65..66" is 65 .. 66,
// "65." and "3foo" are errors, hex integers take no fraction or exponent.
#include "script/lexer.hpp"

#include <charconv>
#include <cstdio>
#include <string>
#include <system_error>

#include "servotree/bt/errors.hpp"

namespace servotree::bt::script {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isHexDigit(char c) { return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isNameChar(char c) { return isLetter(c) || isDigit(c); }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

/// A character as an error message shows it: printable ASCII as is, anything else as \xNN.
std::string showChar(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x20 && byte < 0x7f) return std::string(1, c);
  char buffer[8];
  std::snprintf(buffer, sizeof(buffer), "\\x%02X", byte);
  return buffer;
}

class Lexer {
 public:
  explicit Lexer(std::string_view code) : code_(code) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    while (true) {
      while (i_ < code_.size() && isSpace(code_[i_])) ++i_;
      if (i_ >= code_.size()) break;
      tokens.push_back(next());
    }
    tokens.push_back(Token{TokenKind::End, code_.substr(code_.size()), code_.size()});
    return tokens;
  }

 private:
  [[noreturn]] void fail(std::size_t position, const std::string& problem) const {
    throw ScriptError(std::string(code_), position, problem);
  }

  char at(std::size_t index) const { return index < code_.size() ? code_[index] : '\0'; }

  Token make(TokenKind kind, std::size_t start, std::size_t length) {
    i_ = start + length;
    return Token{kind, code_.substr(start, length), start};
  }

  Token next() {
    const std::size_t start = i_;
    const char c = code_[i_];
    if (c == '\'' || c == '"') return string(start, c);
    if (isDigit(c)) return number(start);
    if (isLetter(c) || c == '@') return name(start);

    const char n = at(start + 1);
    switch (c) {
      case '.':
        if (n == '.') return make(TokenKind::DotDot, start, 2);
        fail(start, "unexpected '.' (the string concatenation operator is '..')");
      case '&': return n == '&' ? make(TokenKind::AmpAmp, start, 2) : make(TokenKind::Amp, start, 1);
      case '|': return n == '|' ? make(TokenKind::PipePipe, start, 2) : make(TokenKind::Pipe, start, 1);
      case '=': return n == '=' ? make(TokenKind::EqualEqual, start, 2) : make(TokenKind::Equal, start, 1);
      case '!': return n == '=' ? make(TokenKind::BangEqual, start, 2) : make(TokenKind::Bang, start, 1);
      case '<': return n == '=' ? make(TokenKind::LessEqual, start, 2) : make(TokenKind::Less, start, 1);
      case '>': return n == '=' ? make(TokenKind::GreaterEqual, start, 2) : make(TokenKind::Greater, start, 1);
      case ':': return n == '=' ? make(TokenKind::ColonEqual, start, 2) : make(TokenKind::Colon, start, 1);
      case '+': return n == '=' ? make(TokenKind::PlusEqual, start, 2) : make(TokenKind::Plus, start, 1);
      case '-': return n == '=' ? make(TokenKind::MinusEqual, start, 2) : make(TokenKind::Minus, start, 1);
      case '*': return n == '=' ? make(TokenKind::StarEqual, start, 2) : make(TokenKind::Star, start, 1);
      case '/': return n == '=' ? make(TokenKind::SlashEqual, start, 2) : make(TokenKind::Slash, start, 1);
      case '^': return make(TokenKind::Caret, start, 1);
      case '~': return make(TokenKind::Tilde, start, 1);
      case '?': return make(TokenKind::Question, start, 1);
      case '(': return make(TokenKind::LeftParen, start, 1);
      case ')': return make(TokenKind::RightParen, start, 1);
      case ';': return make(TokenKind::Semicolon, start, 1);
      default: break;
    }
    fail(start, "unknown character '" + showChar(c) + "'");
  }

  // No escapes inside strings, as in BT.CPP: a string ends at the next quote of its kind.
  Token string(std::size_t start, char quote) {
    const std::size_t close = code_.find(quote, start + 1);
    if (close == std::string_view::npos)
      fail(start, std::string("unterminated string (no closing ") + quote + ")");
    Token token{TokenKind::String, code_.substr(start + 1, close - start - 1), start};
    i_ = close + 1;
    return token;
  }

  Token name(std::size_t start) {
    std::size_t end = start + 1;
    while (end < code_.size() && isNameChar(code_[end])) ++end;
    if (code_[start] == '@' && end == start + 1)
      fail(start, "expected a variable name after '@'");
    const std::string_view text = code_.substr(start, end - start);
    TokenKind kind = TokenKind::Identifier;
    if (text == "true") kind = TokenKind::True;
    else if (text == "false") kind = TokenKind::False;
    return make(kind, start, end - start);
  }

  /// Where the text glued to a number ends: letters, digits and single dots belong to it,
  /// so that an error shows "3foo" or "0x1F.5" whole. ".." is an operator, not glue.
  std::size_t gluedEnd(std::size_t end) const {
    while (end < code_.size() && (isNameChar(code_[end]) || (code_[end] == '.' && at(end + 1) != '.'))) ++end;
    return end;
  }

  [[noreturn]] void failNumber(std::size_t start, std::size_t end, const char* why) const {
    fail(start, "invalid number '" + std::string(code_.substr(start, gluedEnd(end) - start)) + "'" + why);
  }

  /// A letter, digit or '.' glued to a complete number makes it invalid ("3foo", "1.5.2").
  void rejectSuffix(std::size_t start, std::size_t end) const {
    if (gluedEnd(end) != end) failNumber(start, end, "");
  }

  Token number(std::size_t start) {
    if (code_[start] == '0' && (at(start + 1) == 'x' || at(start + 1) == 'X')) return hexNumber(start);
    std::size_t end = start;
    while (end < code_.size() && isDigit(code_[end])) ++end;
    bool real = false;
    // "65..66" is 65 .. 66: a '.' followed by '.' is the concatenation operator.
    if (at(end) == '.' && at(end + 1) != '.') {
      if (!isDigit(at(end + 1))) failNumber(start, end, ": expected digits after '.'");
      real = true;
      ++end;
      while (end < code_.size() && isDigit(code_[end])) ++end;
    }
    if (at(end) == 'e' || at(end) == 'E') {
      std::size_t exponent = end + 1;
      if (at(exponent) == '+' || at(exponent) == '-') ++exponent;
      if (!isDigit(at(exponent))) failNumber(start, exponent, ": expected digits in the exponent");
      real = true;
      end = exponent;
      while (end < code_.size() && isDigit(code_[end])) ++end;
    }
    rejectSuffix(start, end);

    Token token = make(real ? TokenKind::Real : TokenKind::Integer, start, end - start);
    const char* first = code_.data() + start;
    const char* last = code_.data() + end;
    if (real) {
      auto [ptr, error] = std::from_chars(first, last, token.real);
      if (error == std::errc::result_out_of_range || ptr != last)
        fail(start, "real number '" + std::string(token.text) + "' is out of range");
    } else {
      auto [ptr, error] = std::from_chars(first, last, token.integer);
      if (error != std::errc() || ptr != last)
        fail(start, "integer '" + std::string(token.text) + "' is out of range (64-bit signed)");
    }
    return token;
  }

  Token hexNumber(std::size_t start) {
    std::size_t end = start + 2;
    while (end < code_.size() && isHexDigit(code_[end])) ++end;
    if (end == start + 2) failNumber(start, end, ": expected hexadecimal digits after '0x'");
    rejectSuffix(start, end);
    Token token = make(TokenKind::Integer, start, end - start);
    auto [ptr, error] = std::from_chars(code_.data() + start + 2, code_.data() + end, token.integer, 16);
    if (error != std::errc() || ptr != code_.data() + end)
      fail(start, "integer '" + std::string(token.text) + "' is out of range (64-bit signed)");
    return token;
  }

  std::string_view code_;
  std::size_t i_ = 0;
};

}  // namespace

std::string_view spell(TokenKind kind) {
  switch (kind) {
    case TokenKind::Integer: return "integer";
    case TokenKind::Real: return "real number";
    case TokenKind::String: return "string";
    case TokenKind::Identifier: return "name";
    case TokenKind::True: return "'true'";
    case TokenKind::False: return "'false'";
    case TokenKind::Plus: return "'+'";
    case TokenKind::Minus: return "'-'";
    case TokenKind::Star: return "'*'";
    case TokenKind::Slash: return "'/'";
    case TokenKind::DotDot: return "'..'";
    case TokenKind::Amp: return "'&'";
    case TokenKind::Pipe: return "'|'";
    case TokenKind::Caret: return "'^'";
    case TokenKind::Tilde: return "'~'";
    case TokenKind::Bang: return "'!'";
    case TokenKind::AmpAmp: return "'&&'";
    case TokenKind::PipePipe: return "'||'";
    case TokenKind::EqualEqual: return "'=='";
    case TokenKind::BangEqual: return "'!='";
    case TokenKind::Less: return "'<'";
    case TokenKind::LessEqual: return "'<='";
    case TokenKind::Greater: return "'>'";
    case TokenKind::GreaterEqual: return "'>='";
    case TokenKind::ColonEqual: return "':='";
    case TokenKind::Equal: return "'='";
    case TokenKind::PlusEqual: return "'+='";
    case TokenKind::MinusEqual: return "'-='";
    case TokenKind::StarEqual: return "'*='";
    case TokenKind::SlashEqual: return "'/='";
    case TokenKind::Question: return "'?'";
    case TokenKind::Colon: return "':'";
    case TokenKind::LeftParen: return "'('";
    case TokenKind::RightParen: return "')'";
    case TokenKind::Semicolon: return "';'";
    case TokenKind::End: return "the end of the script";
  }
  return "?";
}

std::vector<Token> tokenize(std::string_view code) { return Lexer(code).run(); }

}  // namespace servotree::bt::script
