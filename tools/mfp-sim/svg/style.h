// The picture's page layout, colours and layers: what every drawing part of
// the SVG writer agrees on.
#pragma once

#include "mfp.h"

namespace sim {
namespace svg_detail {

// Not M_PI: that is POSIX, not standard C++ (mingw-w64 hides it under -std=c++17).
constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

// ------------------------------------------------------------------ layout
constexpr double kWidth = 1200;
constexpr double kLeft = 78;   // plot area's left edge
constexpr double kRight = 24;  // and the margin after it
constexpr double kPlotW = kWidth - kLeft - kRight;
constexpr int kMaxPanels = 10;         // characters drawn; a crowd shows its first few
constexpr double kMinStepPx = 0.8;     // polyline decimation: drop points closer than this
constexpr double kDotSpacingPx = 3.0;  // contacts and footprint dots: at most one per this
constexpr int kTerrainSamples = 550;   // rays per terrain profile
constexpr double kFontSize = 11;

// ------------------------------------------------------------------ colours
constexpr const char *kLimbName[MFP_LIMB_COUNT] = {"left foot", "right foot", "left hand", "right hand"};
constexpr const char *kLimbColour[MFP_LIMB_COUNT] = {"#1f6fb4", "#d62728", "#2ca02c", "#e07b00"};
constexpr const char *kPelvisColour = "#7b3fa0";
constexpr const char *kBodyColour = "#1a1a1a";  // the back turned by body_rotation (the animated one: kFkColour)
constexpr const char *kFkColour = "#8a8a8a";
constexpr const char *kTerrainFill = "#e6dcc6";
constexpr const char *kTerrainLine = "#8c7a5b";
constexpr const char *kText = "#222222";

// ------------------------------------------------------------------ layers
// Each layer is one group of the document holding every panel's part of it,
// in this order (later layers drawn over earlier ones).
enum Layer { kAxes, kTerrain, kSegments, kFk, kPelvis, kBody, kIk, kContacts, kPlants, kFootprints, kLabels, kLayerCount };
constexpr const char *kLayerId[kLayerCount] = {"axes",     "terrain",  "segments", "fk-paths",   "pelvis", "body",
                                               "ik-paths", "contacts", "plants",   "footprints", "labels"};
// The layer group's own attributes: one place for every panel's strokes.
constexpr const char *kLayerStyle[kLayerCount] = {
    "",
    "",
    "",
    "fill=\"none\" stroke=\"#8a8a8a\" stroke-width=\"1\" stroke-dasharray=\"4,3\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
    "fill=\"none\" stroke=\"#7b3fa0\" stroke-width=\"1.6\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
    "fill=\"none\" stroke-linecap=\"round\"",
    "fill=\"none\" stroke-width=\"1.6\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
    "fill-opacity=\"0.75\"",
    "stroke=\"#ffffff\" stroke-width=\"0.6\"",
    "",
    "",
};

}  // namespace svg_detail
}  // namespace sim
