#include "report/run_folder.h"

#include <stdlib.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "common/interrupt.h"
#include "output/output_dir.h"
#include "report/figures.h"
#include "report/html_report.h"
#include "report/picture_support.h"
#include "report/run_video.h"

namespace amr {
namespace {

// job(0) … job(n-1) on every core: hardware_concurrency − 1 threads start on them at once, and
// the caller joins them after `own_work`. The first exception stops the rest and is rethrown.
template <class Job, class Own>
void onEveryCore(size_t n, Job job, Own own_work) {
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_lock;
  auto take = [&] {
    for (size_t i = next++; i < n; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> hold(failure_lock);
        if (!failure) failure = std::current_exception();
        next = n;
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> helpers;
  for (unsigned k = 1; k < cores && k < n; ++k) helpers.emplace_back(take);
  try {
    own_work();
  } catch (...) {
    next = n;
    for (auto& t : helpers) t.join();
    throw;
  }
  take();
  for (auto& t : helpers) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

void writeRunFolder(const std::vector<ScenarioRun>& runs, const OutputTarget& out_dir,
                    const PictureOverrides& pic, std::FILE* progress) {
  OutputDir out(out_dir);
  writeRunData(runs, out);
  if constexpr (!kPicturesBuilt) {
    if (pic.enabled && progress)
      std::fprintf(progress, "amrtwin: note: %s: data only\n", kPicturesNotBuilt);
  } else if (pic.enabled) {
    // The pictures are drawn on every core by the threads below: llvmpipe's own rasteriser
    // threads would only wait on each other (15 % more CPU a video frame). Read when the first
    // GL context is made; a value the user set is kept.
    ::setenv("LP_NUM_THREADS", "0", 0);
    std::vector<PictureOptions> options;
    std::vector<size_t> with_video;
    for (size_t i = 0; i < runs.size(); ++i) {
      options.push_back(pic.applyTo(runs[i].scenario->pictures));
      if (options.back().video) with_video.push_back(i);
    }
    // The videos are most of the pictures' work: they start on the other cores at once, this
    // thread draws the charts and snapshots and then renders videos too.
    std::vector<std::optional<VideoFigure>> videos(runs.size());
    std::vector<ReportSection> sections;
    std::vector<Figure> comparison;
    const auto video = [&](size_t j) {
      const size_t i = with_video[j];
      const std::string dir = scenarioFolder(runs, runs[i]);
      videos[i] = writeRunVideo(runs[i], options[i], out.path(dir + "video"), dir + "video/");
    };
    const auto stills = [&] {
      for (size_t i = 0; i < runs.size(); ++i) {
        const ScenarioRun& r = runs[i];
        const std::string dir = scenarioFolder(runs, r);
        throwIfInterrupted();
        if (progress) std::fprintf(progress, "pictures: %s\n", r.scenario->run.name.c_str());
        sections.push_back(
            {&r, writeScenarioCharts(r, out.path(dir + "charts"), dir + "charts/"),
             writeSnapshots(r, options[i], out.path(dir + "snapshots"), dir + "snapshots/"),
             out.destination().string(), std::nullopt});
      }
      if (runs.size() > 1) {
        comparison = writeComparisonCharts(runs, out.path("charts"));
        for (auto& f : comparison) f.file = "charts/" + f.file;
      }
      if (progress && !with_video.empty())
        std::fprintf(progress, "videos: %zu\n", with_video.size());
    };
    onEveryCore(with_video.size(), video, stills);
    for (size_t i = 0; i < runs.size(); ++i) {
      ReportSection& s = sections[i];
      s.video = videos[i];
      if (runs.size() > 1) {  // each experiment also gets its own page, paths relative to it
        const std::string dir = scenarioFolder(runs, runs[i]);
        ReportSection own = s;
        for (auto* figs : {&own.charts, &own.snapshots})
          for (auto& f : *figs) f.file = f.file.substr(dir.size());
        if (own.video)
          for (std::string* f : {&own.video->file, &own.video->poster}) *f = f->substr(dir.size());
        writeTextFile(out.path(dir + "report.html"),
                      htmlReport("amrtwin: " + runs[i].scenario->run.name, {own}, {}));
      }
    }
    const std::string title = runs.size() == 1 ? "amrtwin: " + runs[0].scenario->run.name
                                               : "amrtwin: experiments compared";
    writeTextFile(out.path("report.html"), htmlReport(title, sections, comparison));
  }
  out.commit();
}

}  // namespace amr
