#pragma once
// Level track with signals at x_0 = 0 < x_1 < ... < x_n (metres).

#include <string>
#include <vector>

namespace ttsep {

struct Track {
  std::vector<double> signals_m;

  int n_sections() const { return static_cast<int>(signals_m.size()) - 1; }
  double length_m() const { return signals_m.back() - signals_m.front(); }
  // Empty when valid, otherwise a message naming the field and value.
  std::string validate(const std::string& prefix = "track.signals") const;
};

}  // namespace ttsep
