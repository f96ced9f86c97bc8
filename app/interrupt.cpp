#include "app/interrupt.h"

#include <csignal>

namespace defvol::app {

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void onInterrupt(int) {
  g_interrupted.store(true);
}

}  // namespace

InterruptScope::InterruptScope() {
  g_interrupted.store(false);
  previous_int_ = std::signal(SIGINT, onInterrupt);
  previous_term_ = std::signal(SIGTERM, onInterrupt);
}

InterruptScope::~InterruptScope() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

const std::atomic<bool>& InterruptScope::flag() {
  return g_interrupted;
}

}  // namespace defvol::app
