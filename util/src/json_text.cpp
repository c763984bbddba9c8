#include "servotree/util/json_text.hpp"

#include <nlohmann/json.hpp>

namespace servotree::util {

std::string jsonString(std::string_view text) {
  return nlohmann::json(std::string(text)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace servotree::util
