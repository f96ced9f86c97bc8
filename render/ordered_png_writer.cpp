#include "render/ordered_png_writer.h"

#include <cassert>
#include <exception>
#include <utility>

#include "core/atomic_file.h"

namespace defvol::render {

namespace {

/// encodePng, with an exception (out of memory) turned into the file's error.
Result<std::string> encodeOrError(const Image& image, const PngOptions& options) {
  try {
    return encodePng(image, options);
  } catch (const std::exception& e) {
    return Error{std::string("PNG encoding failed: ") + e.what()};
  }
}

Status writeOrError(const std::string& path, const Result<std::string>& bytes) {
  if (!bytes)
    return Error{"cannot write " + path + ": " + bytes.error().message};
  try {
    return writeFileAtomically(path, bytes.value());
  } catch (const std::exception& e) {
    return Error{"cannot write " + path + ": " + e.what()};
  }
}

}  // namespace

OrderedPngWriter::OrderedPngWriter(int threads, PngOptions options) : options_(options) {
  assert(threads >= 0);
  // Room for every spare up front: recycling on a worker must not allocate (nor throw there).
  spares_.reserve(std::size_t(threads) + 2);
  for (int i = 0; i < threads; ++i)
    workers_.emplace_back([this] { work(); });
}

OrderedPngWriter::~OrderedPngWriter() {
  cancel();
}

bool OrderedPngWriter::full(std::size_t image_bytes) const {
  const std::size_t pending = pushed_ - written_;
  if (pending == 0)
    return false;
  return pending >= workers_.size() + 1 || (pending + 1) * image_bytes > kQueuedBytes;
}

Status OrderedPngWriter::push(std::string path, Image image) {
  if (workers_.empty()) {
    if (error_)
      return *error_;
    if (stopping_)
      return Error{"the PNG writer was cancelled"};
    Status ok = writeOrError(path, encodeOrError(image, options_));
    if (!ok)
      error_ = ok.error();
    else if (spares_.size() < spares_.capacity())
      spares_.push_back(std::move(image));
    return ok;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  turn_changed_.wait(lock, [&] { return error_ || stopping_ || !full(image.rgba.size()); });
  if (error_)
    return *error_;
  if (stopping_)
    return Error{"the PNG writer was cancelled"};
  queue_.push_back(Job{std::move(path), std::move(image), pushed_++});
  work_ready_.notify_one();
  return Ok{};
}

Image OrderedPngWriter::spare() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spares_.empty())
    return {};
  Image image = std::move(spares_.back());
  spares_.pop_back();
  return image;
}

Status OrderedPngWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  turn_changed_.wait(lock, [&] { return written_ == pushed_ || stopping_; });
  if (error_)
    return *error_;
  if (stopping_)
    return Error{"the PNG writer was cancelled"};
  return Ok{};
}

void OrderedPngWriter::cancel() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    // Jobs never taken (the last pushed) are dropped; those taken finish their turns without
    // writing, except the one being written, which completes whole.
    pushed_ -= queue_.size();
    queue_.clear();
  }
  work_ready_.notify_all();
  turn_changed_.notify_all();
  for (std::thread& t : workers_) {
    if (t.joinable())
      t.join();
  }
}

void OrderedPngWriter::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty())
      return;  // stopping, nothing left
    Job job = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    Result<std::string> bytes = encodeOrError(job.image, options_);
    writeInTurn(job, std::move(bytes));
    lock.lock();
  }
}

void OrderedPngWriter::writeInTurn(Job& job, Result<std::string> bytes) {
  std::unique_lock<std::mutex> lock(mutex_);
  turn_changed_.wait(lock, [&] { return written_ == job.index; });
  if (!error_ && !stopping_) {
    // Only the job whose turn it is writes, so files appear in queue order and one at a time
    // (core/atomic_file.h's signal handler tracks one temporary).
    lock.unlock();
    Status ok = writeOrError(job.path, bytes);
    lock.lock();
    if (!ok && !error_)
      error_ = ok.error();
  }
  if (spares_.size() < spares_.capacity())
    spares_.push_back(std::move(job.image));
  ++written_;
  turn_changed_.notify_all();
}

}  // namespace defvol::render
