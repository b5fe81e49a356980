#include "signal_quitter.h"

#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QSocketNotifier>
#include <csignal>

namespace apfm::plotter {

namespace {

int g_fds[2] = {-1, -1};  // [0] written by the handler, [1] read by the notifier
struct sigaction g_old_term, g_old_int;

void onSignal(int signal_number) {
  const unsigned char byte = static_cast<unsigned char>(signal_number);
  // Nothing to do on failure: a full socket already holds a request to quit.
  [[maybe_unused]] const ssize_t n = ::write(g_fds[0], &byte, 1);
}

}  // namespace

SignalQuitter::SignalQuitter(QObject* parent) : QObject(parent) {
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, g_fds) != 0) return;
  ::fcntl(g_fds[0], F_SETFL, O_NONBLOCK);
  notifier_ = new QSocketNotifier(g_fds[1], QSocketNotifier::Read, this);
  connect(notifier_, &QSocketNotifier::activated, this, &SignalQuitter::readSignal);
  struct sigaction action = {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGTERM, &action, &g_old_term);
  ::sigaction(SIGINT, &action, &g_old_int);
}

SignalQuitter::~SignalQuitter() {
  if (!notifier_) return;
  ::sigaction(SIGTERM, &g_old_term, nullptr);
  ::sigaction(SIGINT, &g_old_int, nullptr);
  delete notifier_;
  ::close(g_fds[0]);
  ::close(g_fds[1]);
  g_fds[0] = g_fds[1] = -1;
}

void SignalQuitter::readSignal() {
  unsigned char byte = 0;
  if (::read(g_fds[1], &byte, 1) == 1) received_ = byte;
  QCoreApplication::quit();
}

}  // namespace apfm::plotter
