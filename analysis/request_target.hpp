// SimRip — writing a request target as a client would: percent-encoded values, decimal numbers.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace simrip {

//! `text` with every byte but RFC 3986's unreserved ones (A-Z a-z 0-9 - . _ ~) as %XX.
std::string PercentEncode(std::string_view text);

//! A JSON number or string as a query-string value: numbers in their shortest round-trip
//! decimal form ("2.5", "1e-05"), an array of numbers joined by commas ("0,0.1,1.5"), strings
//! as they are. The result is not yet percent-encoded.
std::string ParameterText(const nlohmann::json& value);

//! Appends "name=VALUE" to `target`, after '?' for the first parameter and '&' after that.
void AppendParameter(std::string& target, std::string_view name, const nlohmann::json& value);

}  // namespace simrip
