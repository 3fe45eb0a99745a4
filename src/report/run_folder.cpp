#include "report/run_folder.h"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "common/interrupt.h"
#include "output/output_dir.h"
#include "report/figures.h"
#include "report/html_report.h"
#include "report/picture_support.h"
#include "report/run_video.h"

namespace amr {
namespace {
// The terminal's frame count is redrawn every this many frames (a second of video) and at the end.
constexpr long kFramesShownEvery = kVideoFps;
}  // namespace

struct RunFolderWriter::Impl {
  OutputDir out;
  PictureOverrides pic;
  size_t scenarios;
  std::FILE* progress;
  std::vector<ScenarioRun> runs;        // reserved for every scenario: add() never moves one
  std::vector<PictureOptions> options;  // by run, reserved as runs
  std::vector<std::optional<VideoFigure>> videos;  // by run

  // The videos to draw, by run, and who draws them: hardware_concurrency − 1 threads from the
  // start, this one in write(). The first failure stops the rest and is rethrown by write().
  std::mutex lock;
  std::condition_variable wake;
  std::deque<size_t> queued;
  bool closing = false;
  std::exception_ptr failure;
  std::vector<std::thread> drawers;
  // Frames encoded so far by every drawer, of frames_total once the last video is queued; shown
  // on a terminal as they go once only the videos are left ("videos: 120 / 471 frames").
  std::atomic<long> frames_done{0};
  long frames_total = 0;
  std::atomic<bool> show_frames{false};
  std::mutex print_lock;

  Impl(const OutputTarget& t, const PictureOverrides& p, size_t n, std::FILE* f)
      : out(t), pic(p), scenarios(n), progress(f), videos(n) {
    runs.reserve(n);
    options.reserve(n);  // read by the drawers while add() appends
  }

  bool drawsVideos() const { return kPicturesBuilt && pic.enabled && pic.video; }

  void drawVideo(size_t i) {
    if constexpr (kPicturesBuilt) {  // else never queued; and writeRunVideo is not linked
      const std::string dir = scenarioFolder(scenarios, runs[i]);
      videos[i] = writeRunVideo(runs[i], options[i], out.path(dir + "video"), dir + "video/",
                                [this] { frameDone(); });
    }
  }
  void frameDone() {
    const long done = ++frames_done;
    if (!show_frames || (done % kFramesShownEvery != 0 && done != frames_total)) return;
    const std::lock_guard<std::mutex> hold(print_lock);
    std::fprintf(progress, "\rvideos: %ld / %ld frames", done, frames_total);
    std::fflush(progress);
  }
  // Draws queued videos until none is left (`wait`: until closing).
  void drawQueued(bool wait) {
    std::unique_lock<std::mutex> hold(lock);
    for (;;) {
      if (wait) wake.wait(hold, [&] { return closing || !queued.empty(); });
      if (queued.empty()) return;
      const size_t i = queued.front();
      queued.pop_front();
      hold.unlock();
      try {
        drawVideo(i);
        hold.lock();
      } catch (...) {
        hold.lock();
        if (!failure) failure = std::current_exception();
        queued.clear();
      }
    }
  }
  void stopDrawers() {
    {
      const std::lock_guard<std::mutex> hold(lock);
      closing = true;
    }
    wake.notify_all();
    for (auto& t : drawers) t.join();
    drawers.clear();
  }
  void writePictures();
};

RunFolderWriter::RunFolderWriter(const OutputTarget& out_dir, const PictureOverrides& pictures,
                                 size_t scenarios, std::FILE* progress)
    : impl_(std::make_unique<Impl>(out_dir, pictures, scenarios, progress)) {
  if (!impl_->drawsVideos()) return;
  // The pictures are drawn on every core by the threads here: llvmpipe's own rasteriser threads
  // would only wait on each other (15 % more CPU a video frame). Read when the first GL context is
  // made; a value the user set is kept.
  ::setenv("LP_NUM_THREADS", "0", 0);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned k = 1; k < cores && k < scenarios; ++k)
    impl_->drawers.emplace_back([m = impl_.get()] { m->drawQueued(true); });
}

RunFolderWriter::~RunFolderWriter() {
  {
    const std::lock_guard<std::mutex> hold(impl_->lock);
    impl_->queued.clear();  // a run failed or was interrupted: the videos under way end theirs
  }
  impl_->stopDrawers();
}

const ScenarioRun& RunFolderWriter::add(ScenarioRun run) {
  Impl& m = *impl_;
  if (m.runs.size() == m.scenarios)
    throw std::logic_error("RunFolderWriter: more runs than the scenarios announced");
  m.runs.push_back(std::move(run));
  const ScenarioRun& r = m.runs.back();
  m.options.push_back(m.pic.applyTo(r.scenario->pictures));
  if (m.drawsVideos() && m.options.back().video) {
    {
      const std::lock_guard<std::mutex> hold(m.lock);
      if (!m.failure) m.queued.push_back(m.runs.size() - 1);
    }
    m.wake.notify_one();
  }
  return r;
}

const std::vector<ScenarioRun>& RunFolderWriter::runs() const { return impl_->runs; }

void RunFolderWriter::Impl::writePictures() {
  if constexpr (kPicturesBuilt) {  // else not called; and the pictures' code is not linked
    // This thread draws the charts and snapshots while the videos go on, then draws videos too.
    std::vector<ReportSection> sections;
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
    std::vector<Figure> comparison;
    if (runs.size() > 1) {
      comparison = writeComparisonCharts(runs, out.path("charts"));
      for (auto& f : comparison) f.file = "charts/" + f.file;
    }
    if (progress && drawsVideos()) {
      for (size_t i = 0; i < runs.size(); ++i)
        if (options[i].video) frames_total += videoPlan(runs[i], options[i]).frames;
      if (::isatty(::fileno(progress))) {
        const std::lock_guard<std::mutex> hold(print_lock);
        std::fprintf(progress, "videos: %ld / %ld frames", frames_done.load(), frames_total);
        std::fflush(progress);
        show_frames = true;
      } else {
        std::fprintf(progress, "videos: finishing (%ld frames)\n", frames_total);
      }
    }
    drawQueued(false);
    stopDrawers();
    if (show_frames) std::fprintf(progress, "\n");
    if (failure) std::rethrow_exception(failure);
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
}

void RunFolderWriter::write() {
  Impl& m = *impl_;
  if (m.runs.size() != m.scenarios)
    throw std::logic_error("RunFolderWriter: fewer runs than the scenarios announced");
  writeRunData(m.runs, m.out);
  if constexpr (!kPicturesBuilt) {
    if (m.pic.enabled && m.progress)
      std::fprintf(m.progress, "amrtwin: note: %s: data only\n", kPicturesNotBuilt);
  } else if (m.pic.enabled) {
    m.writePictures();
  }
  m.out.commit();
}

}  // namespace amr
