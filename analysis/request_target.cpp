// SimRip — percent-encoding and parameter values for the requests a query line stands for.
#include "analysis/request_target.hpp"

#include <cctype>

namespace simrip {

std::string PercentEncode(std::string_view text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string encoded;
  encoded.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isalnum(byte) || c == '-' || c == '.' || c == '_' || c == '~') {
      encoded += c;
    } else {
      encoded += '%';
      encoded += kHex[byte >> 4];
      encoded += kHex[byte & 0x0F];
    }
  }
  return encoded;
}

std::string ParameterText(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (!value.is_array()) return value.dump();
  std::string joined;
  for (const nlohmann::json& item : value) {
    if (!joined.empty()) joined += ',';
    joined += item.dump();
  }
  return joined;
}

void AppendParameter(std::string& target, std::string_view name, const nlohmann::json& value) {
  target += target.find('?') == std::string::npos ? '?' : '&';
  target += name;
  target += '=';
  target += PercentEncode(ParameterText(value));
}

}  // namespace simrip
