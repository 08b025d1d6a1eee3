// Text for the picture (text.h).
#include "text.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include <vector>

namespace sim {
namespace svg_detail {

void appendf(std::string *out, const char *fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n < 0) return;
  if ((size_t)n < sizeof buf) {
    out->append(buf, (size_t)n);
    return;
  }
  std::vector<char> big((size_t)n + 1);
  va_start(ap, fmt);
  vsnprintf(big.data(), big.size(), fmt, ap);
  va_end(ap);
  out->append(big.data(), (size_t)n);
}

std::string xml(const std::string &s) {
  std::string o;
  o.reserve(s.size());
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = (unsigned char)s[i];
    if (c < 0x80) {
      switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        case '\'': o += "&apos;"; break;
        case '\t': case '\n': case '\r': o += ' '; break;
        default: o += c < 0x20 || c == 0x7F ? '?' : (char)c;
      }
      ++i;
      continue;
    }
    size_t len = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    bool ok = len > 0 && i + len <= s.size();
    for (size_t k = 1; ok && k < len; ++k) ok = ((unsigned char)s[i + k] & 0xC0) == 0x80;
    if (ok && len >= 3) {
      const unsigned char c1 = (unsigned char)s[i + 1];
      if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) ||  // overlong, surrogate
          (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90) ||  // overlong, past U+10FFFF
          (c == 0xEF && c1 == 0xBF && (unsigned char)s[i + 2] >= 0xBE))  // U+FFFE, U+FFFF
        ok = false;
    }
    if (!ok) {
      o += '?';
      ++i;
      continue;
    }
    o.append(s, i, len);
    i += len;
  }
  return o;
}

double text_width(const std::string &s, double size) {
  size_t glyphs = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++glyphs;
  return (double)glyphs * size * 0.6;
}

std::string num(double v, int decimals) {
  char buf[64];
  snprintf(buf, sizeof buf, "%.*f", decimals, v);
  if (strspn(buf, "-0.") == strlen(buf) && buf[0] == '-') return std::string(buf + 1);
  return buf;
}

}  // namespace svg_detail
}  // namespace sim
