/* Interrupts: on SIGINT, SIGTERM or SIGHUP, remove the registered temporaries, kill the
 * registered children and exit with 128 + the signal (core.h, "interrupts"). */
#define _GNU_SOURCE /* getdents64, struct dirent64 */
#include "core.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdatomic.h>
#include <string.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include <sys/wait.h>
#include <unistd.h>

/* ---------------------------------------------------------------- the tables */

typedef struct tmp_slot {
  volatile sig_atomic_t used; /* written last on register, first on unregister */
  pid_t owner;
  char path[4200];
} tmp_slot;

typedef struct child_slot {
  volatile sig_atomic_t used;
  pid_t owner;
  pid_t pid;
} child_slot;

static tmp_slot tmps[PX_SIGNALS_MAX_TMP];
static child_slot children[PX_SIGNALS_MAX_CHILD];
static pid_t main_pid; /* the process that installed the handler */

static const int caught[] = {SIGINT, SIGTERM, SIGHUP};
#define NCAUGHT ((int)(sizeof caught / sizeof caught[0]))

int px_signals_register_tmp(const char *path) {
  if (!path || !path[0] || strlen(path) >= sizeof tmps[0].path) return -1;
  for (int i = 0; i < PX_SIGNALS_MAX_TMP; i++) {
    if (tmps[i].used) continue;
    memcpy(tmps[i].path, path, strlen(path) + 1);
    tmps[i].owner = getpid();
    atomic_signal_fence(memory_order_seq_cst); /* the path is complete before it is seen */
    tmps[i].used = 1;
    return 0;
  }
  return -1;
}

void px_signals_unregister_tmp(const char *path) {
  if (!path) return;
  pid_t self = getpid();
  for (int i = PX_SIGNALS_MAX_TMP - 1; i >= 0; i--)
    if (tmps[i].used && tmps[i].owner == self && strcmp(tmps[i].path, path) == 0) {
      tmps[i].used = 0;
      return;
    }
}

int px_signals_register_child(pid_t pid) {
  if (pid <= 0) return -1;
  for (int i = 0; i < PX_SIGNALS_MAX_CHILD; i++) {
    if (children[i].used) continue;
    children[i].pid = pid;
    children[i].owner = getpid();
    atomic_signal_fence(memory_order_seq_cst);
    children[i].used = 1;
    return 0;
  }
  return -1;
}

pid_t px_signals_fork(void) {
  sigset_t hold, old;
  sigemptyset(&hold);
  for (int i = 0; i < NCAUGHT; i++)
    sigaddset(&hold, caught[i]);
  /* held from before the fork until the child is in the table: a signal that arrives in
     between waits, and then finds the child to kill */
  sigprocmask(SIG_BLOCK, &hold, &old);
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid > 0) px_signals_register_child(pid);
#ifdef __linux__
  if (pid == 0) {
    /* dies with its parent, even of SIGKILL (which no handler sees); the parent may be gone
       already, before the request was made */
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(PX_ERUN);
  }
#endif
  sigprocmask(SIG_SETMASK, &old, NULL); /* in the child too: it starts with the old mask */
  return pid;
}

void px_signals_unregister_child(pid_t pid) {
  pid_t self = getpid();
  for (int i = 0; i < PX_SIGNALS_MAX_CHILD; i++)
    if (children[i].used && children[i].owner == self && children[i].pid == pid) {
      children[i].used = 0;
      return;
    }
}

/* ---------------------------------------------------------------- the handler */

/* rm -r of name relative to dirfd, with async-signal-safe calls only; does not follow
 * symbolic links (a link is removed, not its target) */
static void remove_at(int dirfd, const char *name, int depth) {
  if (unlinkat(dirfd, name, 0) == 0 || errno == ENOENT) return;
  if (errno != EISDIR && errno != EPERM) return; /* Linux says EISDIR, POSIX EPERM */
  for (int pass = 0; pass < 4 && depth < 32; pass++) {
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) break;
    union {
      struct dirent64 d;
      char b[8192];
    } buf;
    ssize_t n;
    while ((n = getdents64(fd, buf.b, sizeof buf.b)) > 0) {
      for (ssize_t off = 0; off < n;) {
        const struct dirent64 *d = (const struct dirent64 *)(buf.b + off);
        off += d->d_reclen;
        if (strcmp(d->d_name, ".") == 0 || strcmp(d->d_name, "..") == 0) continue;
        remove_at(fd, d->d_name, depth + 1);
      }
    }
    close(fd);
    /* entries removed while the directory was read can hide others: read it again */
    if (unlinkat(dirfd, name, AT_REMOVEDIR) == 0 || errno != ENOTEMPTY) return;
  }
}

static void say(const char *s) {
  size_t n = strlen(s);
  while (n > 0) {
    ssize_t k = write(STDERR_FILENO, s, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return;
    s += k;
    n -= (size_t)k;
  }
}

static void on_signal(int sig) {
  int saved = errno;
  pid_t self = getpid();
  if (self != main_pid) {
    /* a forked child: its parent cleans up; die of the signal so the parent sees it */
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, NULL);
    raise(sig); /* delivered when the handler returns and the mask is restored */
    errno = saved;
    return;
  }
  for (int i = 0; i < PX_SIGNALS_MAX_CHILD; i++)
    if (children[i].used && children[i].owner == self) {
      kill(children[i].pid, SIGKILL);
      while (waitpid(children[i].pid, NULL, 0) < 0 && errno == EINTR) {
      }
    }
  for (int i = PX_SIGNALS_MAX_TMP - 1; i >= 0; i--)
    if (tmps[i].used && tmps[i].owner == self) remove_at(AT_FDCWD, tmps[i].path, 0);
  say(sig == SIGINT    ? "pitchx: interrupted (SIGINT); temporary output removed\n"
      : sig == SIGTERM ? "pitchx: terminated (SIGTERM); temporary output removed\n"
                       : "pitchx: hung up (SIGHUP); temporary output removed\n");
  _exit(128 + sig);
}

int px_signals_install(void) {
  main_pid = getpid();
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int i = 0; i < NCAUGHT; i++)
    sigaddset(&sa.sa_mask, caught[i]);
  for (int i = 0; i < NCAUGHT; i++) {
    struct sigaction old;
    if (sigaction(caught[i], NULL, &old) != 0) return -1;
    if (old.sa_handler == SIG_IGN) continue; /* nohup and friends: keep it ignored */
    if (sigaction(caught[i], &sa, NULL) != 0) return -1;
  }
  return 0;
}
