// Checks CLI11 leaves to the caller, applied to every numeric option of every command at
// once (so a new option cannot forget them): CLI11 converts with strtoll/strtoull in base
// 0, so "-1" for an unsigned option wraps to 2^64 - 1, "010" is octal 8 and "0x10" is 16;
// and it accepts "nan" and "inf" for floating-point options, and "" for any text option.
#include <cmath>
#include <cstdlib>

#include "command_registry.hpp"

namespace tango::app {
namespace {

// "" if `text` is a plain decimal integer ("-" allowed when `is_signed`), else the message.
// Unsigned values past 2^64 - 1 are refused here: CLI11 would saturate them to 2^64 - 1.
std::string checkDecimal(const std::string& text, bool is_signed) {
  const std::string shown = "'" + text.substr(0, 100) + (text.size() > 100 ? "...'" : "'");
  std::size_t i = 0;
  if (is_signed && !text.empty() && text[0] == '-') i = 1;
  const bool digits = i < text.size() && text.find_first_not_of("0123456789", i) == std::string::npos;
  if (!digits) return shown + ": expected a " + (is_signed ? "" : "non-negative ") + "decimal integer";
  if (text.size() > i + 1 && text[i] == '0') return shown + ": expected a decimal integer without leading zeros";
  static const std::string kMaxUnsigned = "18446744073709551615";
  if (!is_signed && (text.size() > kMaxUnsigned.size() || (text.size() == kMaxUnsigned.size() && text > kMaxUnsigned)))
    return shown + ": expected at most " + kMaxUnsigned;
  return "";
}

std::string checkFinite(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    return "'" + text.substr(0, 100) + "': expected a finite number";
  return "";
}

}  // namespace

void checkOptionValues(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type == "UINT")
      option->check(CLI::Validator([](std::string& s) { return checkDecimal(s, false); }, "", "decimal"));
    else if (type == "INT")
      option->check(CLI::Validator([](std::string& s) { return checkDecimal(s, true); }, "", "decimal"));
    else if (type == "FLOAT")
      option->check(CLI::Validator([](std::string& s) { return checkFinite(s); }, "", "finite"));
    else if (type == "TEXT")  // paths, names, key=value: "" is never meant (--config "" read no file)
      option->check(CLI::Validator([](std::string& s) { return s.empty() ? "expected a non-empty value" : ""; }, "",
                                   "non-empty"));
  }
  for (CLI::App* sub : app.get_subcommands({})) checkOptionValues(*sub);
}

}  // namespace tango::app
