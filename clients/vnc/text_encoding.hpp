// RFB's clipboard messages carry ISO 8859-1; Wayland's text is UTF-8.
#pragma once

#include <string>

namespace bubbles::vnc {

std::string latin1_to_utf8(const std::string& latin1);
// Characters beyond U+00FF, and malformed sequences, become '?'.
std::string utf8_to_latin1(const std::string& utf8);

} // namespace bubbles::vnc
