// Lexer of the script language: turns a script into tokens, each with its 0-based offset.
// Rejects what can never be valid (unknown characters, unterminated strings, malformed
// numbers) with a ScriptError pointing at the offending character.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace servotree::bt::script {

enum class TokenKind : std::uint8_t {
  Integer,     // 42, 0x2A
  Real,        // 1.5, 2e-3
  String,      // 'text' or "text"; text() is the content without quotes
  Identifier,  // name, _name, @name (root blackboard)
  True,
  False,
  Plus, Minus, Star, Slash, DotDot,
  Amp, Pipe, Caret, Tilde, Bang,
  AmpAmp, PipePipe,
  EqualEqual, BangEqual, Less, LessEqual, Greater, GreaterEqual,
  ColonEqual, Equal, PlusEqual, MinusEqual, StarEqual, SlashEqual,
  Question, Colon, LeftParen, RightParen, Semicolon,
  End,
};

struct Token {
  TokenKind kind;
  std::string_view text;  // a view into the script
  std::size_t position;   // 0-based offset of the first character
  std::int64_t integer = 0;
  double real = 0.0;
};

/// How an operator token is written, for error messages ("'+'", "end of script").
std::string_view spell(TokenKind kind);

/// Tokens of `code`, ending with one End token. Throws ScriptError.
std::vector<Token> tokenize(std::string_view code);

}  // namespace servotree::bt::script
