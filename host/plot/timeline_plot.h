// A picture of a topology timeline (Cairo): the Euler characteristic and the number of
// components of the section against the offset, the merged intervals shaded and named, every
// critical value marked and labelled by its index.
#pragma once

#include <string>

#include "files/atomic_file.h"
#include "topology/timeline.h"

namespace hs {

struct TimelinePlotLabels {
  std::string title;
  std::string quantity = "offset";  // the horizontal axis: "offset", or a field's name
  double scale = 1.0;               // axis value = offset * scale (1 / K for a field's isovalues)
};

// Checks that PATH ends in .png or .svg and may be written (files/atomic_file.h's rules).
// Throws std::invalid_argument or FileError.
void check_timeline_plot_path(const std::string& path);

// Draws the timeline into PATH (.png, 1200 x 560 pixels, or .svg), written atomically, or
// staged in `set` to land with its other files. Throws std::invalid_argument for another
// extension, FileError when the file cannot be written.
void write_timeline_plot(const Timeline& tl, const std::string& path, const TimelinePlotLabels& labels,
                         OutputSet* set = nullptr);

}  // namespace hs
