#include "app/distributed/distributed_render.h"

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "app/distributed/row_bands.h"
#include "app/distributed/wire_format.h"
#include "tracer/base/error.h"

namespace tracelab {
namespace {

using Clock = std::chrono::steady_clock;

enum Tag : int { kBand = 11, kRanksDone = 12, kHeartbeat = 13, kFailed = 14 };

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Band {
  int index = 0;
  std::vector<glm::vec3> pixels;  // its rows, top to bottom
};

// Renders one rank's bands on a thread of its own, so that the thread that
// talks MPI stays free to send, receive and beat. Each finished band waits
// in `ready` for that thread.
class BandRenderer {
 public:
  BandRenderer(tracer::Renderer& renderer, const tracer::RenderSettings& settings, int rank,
               int ranks)
      : thread_(
            [this, &renderer, settings, rank, ranks] { run(renderer, settings, rank, ranks); }) {}
  ~BandRenderer() {
    control_.cancel = true;
    thread_.join();
  }

  // Waits at most `wait` for a band or the end; false when there is nothing
  // more (finished, failed or cancelled).
  std::optional<Band> next(std::chrono::milliseconds wait, bool& over) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, wait, [&] { return !ready_.empty() || finished_; });
    over = ready_.empty() && finished_;
    if (ready_.empty()) return std::nullopt;
    Band band = std::move(ready_.front());
    ready_.pop_front();
    return band;
  }
  // After next() said over: the totals, or the exception the thread threw.
  const tracer::FrameStats& totals() const {
    if (error_) std::rethrow_exception(error_);
    return totals_;
  }

 private:
  void run(tracer::Renderer& renderer, tracer::RenderSettings settings, int rank, int ranks) {
    try {
      tracer::Image image;
      tracer::FloatImage linear;
      for (int b = rank; b < band_count(settings.height) && !control_.cancel; b += ranks) {
        const tracer::PixelRect rect = band_rect(b, settings.width, settings.height);
        const tracer::FrameStats frame =
            renderer.render_region(settings, rect, image, &linear, &control_);
        if (!frame.complete) break;
        Band band;
        band.index = b;
        band.pixels.assign(linear.rgb.begin() + ptrdiff_t(size_t(rect.y0) * size_t(rect.x1)),
                           linear.rgb.begin() + ptrdiff_t(size_t(rect.y1) * size_t(rect.x1)));
        totals_.rays += frame.rays;
        totals_.traversal.boxes_tested += frame.traversal.boxes_tested;
        totals_.traversal.triangles_tested += frame.traversal.triangles_tested;
        totals_.cpu_ms += frame.cpu_ms;
        totals_.threads = frame.threads;
        totals_.accel = frame.accel;
        std::lock_guard lock(mutex_);
        ready_.push_back(std::move(band));
        changed_.notify_all();
      }
    } catch (...) {
      error_ = std::current_exception();
    }
    std::lock_guard lock(mutex_);
    finished_ = true;
    changed_.notify_all();
  }

  tracer::RenderControl control_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Band> ready_;
  bool finished_ = false;
  std::exception_ptr error_;
  tracer::FrameStats totals_;
  std::thread thread_;  // last: starts once the rest exists
};

void place(tracer::FloatImage& linear, const Band& band) {
  const tracer::PixelRect rect = band_rect(band.index, linear.width, linear.height);
  const size_t first = size_t(rect.y0) * size_t(linear.width);
  const size_t count = size_t(rect.y1 - rect.y0) * size_t(linear.width);
  if (band.pixels.size() != count)
    throw tracer::RenderError("band " + std::to_string(band.index) + " has " +
                              std::to_string(band.pixels.size()) + " pixels, not " +
                              std::to_string(count));
  std::copy(band.pixels.begin(), band.pixels.end(), linear.rgb.begin() + ptrdiff_t(first));
}

std::string failure_text(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an unknown failure";
  }
}

// Ranks other than 0: render, send each band as it is done, beat while busy.
void serve_bands(ProcessGroup& group, tracer::Renderer& renderer,
                 const tracer::RenderSettings& settings) {
  const std::chrono::milliseconds limit = silence_limit();
  BandRenderer bands(renderer, settings, group.rank(), group.size());
  auto last_sent = Clock::now();
  for (bool over = false; !over;) {
    if (std::optional<Band> band = bands.next(std::chrono::milliseconds(50), over)) {
      WireWriter out;
      out.put(int32_t(band->index)).put_bytes(band->pixels.data(), band->pixels.size() * 12);
      group.send(0, kBand, out.bytes(), limit);
      last_sent = Clock::now();
    } else if (Clock::now() - last_sent >= kHeartbeatInterval) {
      group.send(0, kHeartbeat, {}, limit);
      last_sent = Clock::now();
    }
  }
  tracer::FrameStats totals;
  try {
    totals = bands.totals();
  } catch (...) {
    WireWriter out;
    out.put_text(failure_text(std::current_exception()));
    group.send(0, kFailed, out.bytes(), limit);
    throw;
  }
  WireWriter out;
  out.put(totals.rays).put(totals.traversal).put(totals.cpu_ms).put(int32_t(totals.threads));
  group.send(0, kRanksDone, out.bytes(), limit);
}

// Rank 0: render its own bands, place everyone's, watch for silence.
DistributedFrame gather_bands(ProcessGroup& group, tracer::Renderer& renderer,
                              const tracer::RenderSettings& settings, bool progress) {
  const std::chrono::milliseconds limit = silence_limit();
  const auto start = Clock::now();
  DistributedFrame frame;
  frame.processes = group.size();
  frame.stats.threads = 0;  // a sum over the ranks
  frame.linear = tracer::FloatImage(settings.width, settings.height);
  const int total_bands = band_count(settings.height);
  int bands_placed = 0;
  std::vector<Clock::time_point> last_heard(size_t(group.size()), start);
  std::vector<bool> rank_done(size_t(group.size()), false);
  int ranks_done = 0;
  auto last_progress = start;
  const auto report = [&](bool last) {
    if (!progress) return;
    if (!last && Clock::now() - last_progress < std::chrono::seconds(1)) return;
    last_progress = Clock::now();
    std::fprintf(stderr, "tracelab: %d of %d rows (%d processes), %.1f s\n",
                 std::min(bands_placed * kBandRows, settings.height), settings.height, group.size(),
                 ms_since(start) / 1e3);
  };
  std::optional<Clock::time_point> own_done;
  {
    BandRenderer bands(renderer, settings, 0, group.size());
    bool own_over = false;
    while (ranks_done < group.size()) {
      if (!own_over) {
        std::optional<Band> band = bands.next(std::chrono::milliseconds(0), own_over);
        if (band) {
          const auto placing = Clock::now();
          place(frame.linear, *band);
          frame.place_ms += ms_since(placing);
          ++bands_placed;
        }
        if (own_over) {
          const tracer::FrameStats& own = bands.totals();  // rethrows rank 0's failure
          frame.stats.rays += own.rays;
          frame.stats.traversal.boxes_tested += own.traversal.boxes_tested;
          frame.stats.traversal.triangles_tested += own.traversal.triangles_tested;
          frame.stats.cpu_ms += own.cpu_ms;
          frame.stats.threads += own.threads;  // the others' may have come first
          frame.stats.accel = own.accel;
          rank_done[0] = true;
          ++ranks_done;
          own_done = Clock::now();
        }
      }
      if (std::optional<Message> message =
              group.receive(std::chrono::milliseconds(own_over ? 20 : 2))) {
        const int from = message->from;
        if (from <= 0 || from >= group.size() || rank_done[size_t(from)]) continue;
        last_heard[size_t(from)] = Clock::now();
        WireReader in(message->bytes);
        if (message->tag == kBand) {
          const auto placing = Clock::now();
          Band band;
          band.index = in.get<int32_t>();
          if (band.index < 0 || band.index >= total_bands ||
              band_owner(band.index, group.size()) != from)
            throw tracer::RenderError("rank " + std::to_string(from) + " sent band " +
                                      std::to_string(band.index) + ", not one of its own");
          const tracer::PixelRect rect = band_rect(band.index, settings.width, settings.height);
          band.pixels.resize(size_t(rect.y1 - rect.y0) * size_t(settings.width));
          in.get_bytes(band.pixels.data(), band.pixels.size() * 12);
          place(frame.linear, band);
          frame.place_ms += ms_since(placing);
          ++bands_placed;
        } else if (message->tag == kRanksDone) {
          frame.stats.rays += in.get<tracer::RayCounts>();
          const auto traversal = in.get<tracer::TraversalCounters>();
          frame.stats.traversal.boxes_tested += traversal.boxes_tested;
          frame.stats.traversal.triangles_tested += traversal.triangles_tested;
          frame.stats.cpu_ms += in.get<double>();
          frame.stats.threads += in.get<int32_t>();
          rank_done[size_t(from)] = true;
          ++ranks_done;
        } else if (message->tag == kFailed) {
          throw tracer::RenderError("rank " + std::to_string(from) + ": " + in.get_text());
        }
      }
      for (int r = 1; r < group.size(); ++r)
        if (!rank_done[size_t(r)] && Clock::now() - last_heard[size_t(r)] > limit)
          throw tracer::RenderError("rank " + std::to_string(r) + " of " +
                                    std::to_string(group.size()) + " sent nothing for " +
                                    std::to_string(limit.count() / 1000) +
                                    " s (killed, or its host is gone): the frame is incomplete");
      report(false);
    }
  }
  if (bands_placed != total_bands)
    throw tracer::RenderError("only " + std::to_string(bands_placed) + " of " +
                              std::to_string(total_bands) + " bands arrived");
  if (own_done) frame.wait_ms = ms_since(*own_done);
  frame.stats.render_ms = ms_since(start);
  frame.stats.cores = std::clamp(frame.stats.threads, 1, tracer::hardware_threads());
  report(true);
  return frame;
}

}  // namespace

tracer::Image encode_frame(const tracer::FloatImage& linear) {
  tracer::Image image(linear.width, linear.height);
  for (int y = 0; y < linear.height; ++y)
    for (int x = 0; x < linear.width; ++x) {
      uint8_t* out = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) out[c] = tracer::encode_channel(linear.at(x, y)[c]);
      out[3] = 255;
    }
  return image;
}

DistributedFrame render_distributed(ProcessGroup& group, tracer::Renderer& renderer,
                                    const tracer::RenderSettings& settings, bool progress) {
  const double build_ms = renderer.prepare(settings);  // every rank validates before any renders
  if (group.size() == 1) {                             // one process: exactly render()
    DistributedFrame frame;
    frame.stats = renderer.render(settings, frame.image, nullptr, nullptr, &frame.linear);
    frame.stats.build_ms = build_ms;
    return frame;
  }
  if (group.rank() != 0) {
    serve_bands(group, renderer, settings);
    return {};
  }
  DistributedFrame frame = gather_bands(group, renderer, settings, progress);
  frame.image = encode_frame(frame.linear);
  frame.stats.build_ms = build_ms;
  return frame;
}

}  // namespace tracelab
