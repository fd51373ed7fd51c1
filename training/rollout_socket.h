#pragma once
// Socket options of every learner-worker connection (both ends), so that a dead link is noticed instead of
// blocking a read forever (issue 19): TCP_NODELAY (frames go out at once), TCP keep-alive probes after 5 s
// of silence, every 2 s, 3 unanswered ones end the connection (a peer gone or a link down for about 11 s),
// and TCP_USER_TIMEOUT 15 s (sent data unacknowledged that long ends it). A connection that ends this way
// fails the blocked read or write with an error: the worker connects again, the learner re-queues the task.
// A link that comes back within the probes' window keeps the connection.
namespace xpmarl {

// fd: a connected TCP socket. Throws Error (with errno's text) when the kernel refuses an option.
void tuneRolloutSocket(int fd);

}  // namespace xpmarl
