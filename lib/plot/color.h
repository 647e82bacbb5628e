// Colours for figures, and the colour map heat maps use.
#pragma once

#include <cstdint>

namespace valvemap::plot {

// An sRGB colour, 8 bits per channel.
struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend bool operator==(const Color&, const Color&) = default;
};

// A palette for series, distinct for colour-blind readers (Okabe and Ito, 2008).
inline constexpr Color kBlack{0, 0, 0};
inline constexpr Color kWhite{255, 255, 255};
inline constexpr Color kGrey{160, 160, 160};
inline constexpr Color kBlue{0, 114, 178};
inline constexpr Color kOrange{230, 159, 0};
inline constexpr Color kGreen{0, 158, 115};
inline constexpr Color kVermillion{213, 94, 0};
inline constexpr Color kSkyBlue{86, 180, 233};
inline constexpr Color kPurple{204, 121, 167};

// The i-th colour of the palette above (blue, vermillion, green, orange, sky blue, purple),
// cycling; for series that do not choose their own.
Color SeriesColor(int index);

// The viridis colour map (OpenCV COLORMAP_VIRIDIS) at `fraction` in [0, 1] (clamped): 0 is
// dark purple #440154, 1 is yellow #FDE725. Perceptually uniform, readable in grey.
Color ViridisColor(double fraction);

}  // namespace valvemap::plot
