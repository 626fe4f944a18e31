// UTF-8 validation of text read from users: JSON and TOML hold only UTF-8.
#pragma once

#include <string_view>

namespace bfsi::io {

/// True if `text` is valid UTF-8 (no overlong forms, surrogates or code points above U+10FFFF).
bool is_utf8(std::string_view text);

}  // namespace bfsi::io
