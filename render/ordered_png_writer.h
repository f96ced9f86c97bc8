#pragma once
// PNG files written in the order they are queued while the caller draws the next images: the
// encoding (deflate, the dearest part of putting a frame on disk) runs on worker threads, and
// the files appear one after another in queue order, each whole (core/atomic_file.h). A file's
// bytes are encodePng's, a function of the image and the options alone, so they do not depend
// on the number of threads.
//
// After an error (a file that cannot be written) nothing queued later is written: the files
// on disk are always a prefix of the queue.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/result.h"
#include "render/image.h"
#include "render/png_io.h"

namespace defvol::render {

class OrderedPngWriter {
 public:
  /// threads 0: each push encodes and writes on the calling thread before it returns (no
  /// threads, the serial path). threads ≥ 1: that many encoders; a push waits while threads + 1
  /// images (at most kQueuedBytes, at least one) are queued and not yet written.
  OrderedPngWriter(int threads, PngOptions options);
  /// Cancels: what is not yet written is dropped.
  ~OrderedPngWriter();
  OrderedPngWriter(const OrderedPngWriter&) = delete;
  OrderedPngWriter& operator=(const OrderedPngWriter&) = delete;

  /// Queues `image` to be written to `path`. The first error any file has met so far, if one
  /// has (then the image is not queued).
  Status push(std::string path, Image image);

  /// A buffer to draw the next image into: a written image's, recycled (a fresh 3.7 MB buffer
  /// per 1280x720 frame costs page faults), or an empty image.
  Image spare();

  /// Waits until every queued file is written; the first error, naming its file.
  Status finish();

  /// Drops what is queued and not yet being written, and waits for the file being written (so
  /// no file appears after it returns). Later pushes fail.
  void cancel();

  int threads() const { return static_cast<int>(workers_.size()); }

  /// The most image bytes queued at once (a push waits beyond it; one image always fits).
  static constexpr std::size_t kQueuedBytes = std::size_t(512) << 20;

 private:
  struct Job {
    std::string path;
    Image image;
    std::size_t index = 0;
  };

  void work();
  /// Writes job's bytes once it is its turn, then recycles its buffer. Called unlocked.
  void writeInTurn(Job& job, Result<std::string> bytes);
  bool full(std::size_t image_bytes) const;

  const PngOptions options_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable work_ready_, turn_changed_;
  std::deque<Job> queue_;  ///< pushed, not yet taken by a worker
  std::size_t pushed_ = 0, written_ = 0;
  std::optional<Error> error_;
  bool stopping_ = false;
  std::vector<Image> spares_;
};

}  // namespace defvol::render
