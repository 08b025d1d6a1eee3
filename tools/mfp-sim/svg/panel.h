// Everything drawn for one character, kept by layer until the document is
// put together layer by layer (svg.cpp).
#pragma once

#include <string>

#include "style.h"

namespace sim {
namespace svg_detail {

struct Panel {
  std::string side[kLayerCount], top[kLayerCount];  // the side view's and the top view's parts
  std::string side_clip, top_clip;                  // their clipPath ids
};

}  // namespace svg_detail
}  // namespace sim
