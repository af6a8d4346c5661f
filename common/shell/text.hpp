// UTF-8 as the messages and the JSON report need it: how long the character starting at a
// byte is, or that the byte starts none (a stray continuation byte, an overlong or truncated
// sequence, a UTF-16 surrogate, a code point past U+10FFFF). The rules are those of
// RFC 3629, section 4.
// Introduced in chapter 01.
#pragma once

#include <cstddef>
#include <string_view>

namespace raystep {

// The length (1 to 4) of the valid UTF-8 character at text[at], or 0 when the bytes there
// are not one.
inline std::size_t utf8_length(std::string_view text, std::size_t at)
{
    const auto byte = [&](std::size_t i) {
        return at + i < text.size() ? static_cast<unsigned char>(text[at + i]) : 0u;
    };
    const unsigned lead = byte(0);
    if (lead < 0x80) return 1;
    const auto continuation = [&](std::size_t i, unsigned low = 0x80, unsigned high = 0xbf) {
        return byte(i) >= low && byte(i) <= high;
    };
    // The second byte's range depends on the lead: it rules out overlong forms and surrogates.
    if (lead >= 0xc2 && lead <= 0xdf) return continuation(1) ? 2 : 0;
    if (lead >= 0xe0 && lead <= 0xef) {
        const unsigned low = lead == 0xe0 ? 0xa0 : 0x80;
        const unsigned high = lead == 0xed ? 0x9f : 0xbf;
        return continuation(1, low, high) && continuation(2) ? 3 : 0;
    }
    if (lead >= 0xf0 && lead <= 0xf4) {
        const unsigned low = lead == 0xf0 ? 0x90 : 0x80;
        const unsigned high = lead == 0xf4 ? 0x8f : 0xbf;
        return continuation(1, low, high) && continuation(2) && continuation(3) ? 4 : 0;
    }
    return 0;
}

// A C1 control character (U+0080 to U+009F, in UTF-8 0xC2 0x80 to 0xC2 0x9F): invisible,
// and some terminals act on them as they do on ESC.
inline bool is_c1_control(std::string_view text, std::size_t at)
{
    return at + 1 < text.size() && static_cast<unsigned char>(text[at]) == 0xc2 &&
           static_cast<unsigned char>(text[at + 1]) <= 0x9f;
}

}  // namespace raystep
