// Text for the picture: printf into a string, XML escaping, numbers for
// labels and a rough text width for laying labels out.
#pragma once

#include <string>

namespace sim {
namespace svg_detail {

// Appends printf-formatted text to *out, however long.
void appendf(std::string *out, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

// s as XML character data or attribute text: markup escaped; control
// characters and bytes that are not valid UTF-8 (or not XML characters)
// become '?', so the file stays well-formed whatever a scenario's names hold.
std::string xml(const std::string &s);

// Roughly how wide s is drawn at font size `size`, for placing labels (no
// font metrics).
double text_width(const std::string &s, double size);

// v with `decimals` decimals for a label: never "-0".
std::string num(double v, int decimals);

}  // namespace svg_detail
}  // namespace sim
