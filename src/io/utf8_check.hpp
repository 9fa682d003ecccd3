#pragma once
/// @file utf8_check.hpp
/// @brief Rejects text that is not well-formed UTF-8 before an XML parser sees it.

#include <string>

namespace spindle::detail {

/// Throws ParseError(file, "line L, byte B", reason) at the first ill-formed UTF-8 sequence of
/// `text` (RFC 3629: no truncated sequences, overlong forms, surrogates or code points above
/// U+10FFFF). XML requires a well-formed encoding, and TinyXML trusts a lead byte's length: a
/// truncated sequence at the end of a name makes it read past the end of the buffer.
void checkUtf8(const std::string& text, const std::string& file);

}  // namespace spindle::detail
