#include "apps/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace slidebeam {

Progress::Progress(bool quiet, std::string label)
    : quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      label_(std::move(label)),
      start_(std::chrono::steady_clock::now()) {}

void Progress::update(double fraction, double t) {
  if (quiet_) return;
  fraction = std::min(1.0, std::max(0.0, fraction));
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) {
    if (el - lastDraw_ < 0.1 && fraction < 1.0 - 1e-9) return;  // always draw the end
    lastDraw_ = el;
    const int w = 30, fill = static_cast<int>(std::lround(fraction * w));
    const double eta = fraction > 0 ? el * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%s [%.*s%*s] %3.0f%%  t = %-10.4g ETA %5.1f s ", label_.c_str(), fill,
                 "##############################", w - fill, "", 100 * fraction, t, eta);
    std::fflush(stderr);
    return;
  }
  const int dec = static_cast<int>(std::floor(fraction * 10 + 1e-9));
  if (dec > lastDecile_) {
    lastDecile_ = dec;
    std::fprintf(stderr, "%s %3d%%  t = %.6g  (%.1f s)\n", label_.c_str(), 10 * dec, t, el);
  }
}

void Progress::done() {
  if (!quiet_ && tty_) std::fputc('\n', stderr);
}

}  // namespace slidebeam
