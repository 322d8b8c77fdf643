#pragma once
// The progress of `rcbf campaign` and `rcbf stress` on stderr, drawn from the library's Progress reports
// (CampaignSettings::on_progress, StressSettings::on_progress; the library prints nothing). On a terminal: one bar
// redrawn in place. In a log (stderr not a tty): one line at each tenth of the records. A message (the stress
// suite's scenario lines): one line as it is.
#include "rcbf/walking/batch/campaign.hpp"

#include <cstdio>
#include <string>

#include <unistd.h>

namespace rcbf::cli {

inline void drawProgress(const rcbf::walking::Progress& p) {
  if (p.kind == rcbf::walking::Progress::Kind::Message) {
    std::fprintf(stderr, "%s\n", p.message.c_str());
    std::fflush(stderr);
    return;
  }
  static const bool tty = ::isatty(::fileno(stderr)) != 0;
  const int done = p.done, total = p.total;
  if (!tty && done != total && (total < 10 || done % (total / 10) != 0)) return;
  const int width = 30;
  const int fill = total ? done * width / total : width;
  std::string bar(fill, '#');
  bar.resize(width, '.');
  std::fprintf(stderr, tty ? "\r%s[%s] %d/%d" : "%s[%s] %d/%d", p.label.c_str(), bar.c_str(), done, total);
  for (const auto& [name, c] : p.live) std::fprintf(stderr, "  %s %d/%d ok", name.c_str(), c.successes, c.runs);
  std::fprintf(stderr, "  %.0f s, ETA %.0f s   ", p.elapsed_s, p.eta_s);
  if (done == total || !tty) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace rcbf::cli
