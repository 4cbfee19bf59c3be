#include "overtake/io/interrupt.hpp"

#include <csignal>

namespace overtake::io {

namespace {
volatile std::sig_atomic_t g_interrupt_requested = 0;
extern "C" void overtake_on_interrupt(int) { g_interrupt_requested = 1; }
using Handler = void (*)(int);
Handler g_previous_int = SIG_DFL;
Handler g_previous_term = SIG_DFL;
}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupt_requested = 0;
  g_previous_int = std::signal(SIGINT, overtake_on_interrupt);
  g_previous_term = std::signal(SIGTERM, overtake_on_interrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, g_previous_int == SIG_ERR ? SIG_DFL : g_previous_int);
  std::signal(SIGTERM, g_previous_term == SIG_ERR ? SIG_DFL : g_previous_term);
}

bool InterruptGuard::requested() const { return g_interrupt_requested != 0; }

}  // namespace overtake::io
