#include "servotree/util/json_text.hpp"

#include <nlohmann/json.hpp>

#include "servotree/util/utf8.hpp"

namespace servotree::util {

std::string jsonString(std::string_view text) {
  // Repaired first, one replacement per invalid byte as everywhere else text is made printable;
  // nlohmann_json then escapes what JSON requires.
  return nlohmann::json(toValidUtf8(text)).dump();
}

}  // namespace servotree::util
