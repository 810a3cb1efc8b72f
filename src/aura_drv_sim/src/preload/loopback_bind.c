/* libaura_loopback.so, preloaded (LD_PRELOAD) into every process of a ROS graph that is to
 * listen on loopback only. ROS 1 has no authentication. rospy, rosmaster and roscpp's TCPROS
 * server bind 127.0.0.1 when ROS_IP (or ROS_HOSTNAME) names loopback, but roscpp's XML-RPC
 * server (xmlrpcpp) binds the wildcard address whatever ROS_IP says. While ROS_IP or
 * ROS_HOSTNAME names loopback, this bind() turns a bind to the IPv4 or IPv6 wildcard into the
 * same bind on the loopback address; otherwise, and for every other address, it is libc's. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>

typedef int (*bind_fn)(int, const struct sockaddr*, socklen_t);

static int loopback_only(void) {
  const char* ip = getenv("ROS_IP");
  const char* host = getenv("ROS_HOSTNAME");
  const char* name = (ip && *ip) ? ip : host;  /* ROS_IP takes precedence, as in ROS */
  if (!name || !*name) return 0;
  return strncmp(name, "127.", 4) == 0 || strcmp(name, "localhost") == 0 || strcmp(name, "::1") == 0;
}

int bind(int fd, const struct sockaddr* addr, socklen_t len) {
  static bind_fn real = NULL;
  if (!real) real = (bind_fn)dlsym(RTLD_NEXT, "bind");
  if (addr && loopback_only()) {
    if (addr->sa_family == AF_INET && len >= (socklen_t)sizeof(struct sockaddr_in) &&
        ((const struct sockaddr_in*)addr)->sin_addr.s_addr == htonl(INADDR_ANY)) {
      struct sockaddr_in a;
      memcpy(&a, addr, sizeof a);
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      return real(fd, (const struct sockaddr*)&a, sizeof a);
    }
    if (addr->sa_family == AF_INET6 && len >= (socklen_t)sizeof(struct sockaddr_in6) &&
        memcmp(&((const struct sockaddr_in6*)addr)->sin6_addr, &in6addr_any, sizeof(struct in6_addr)) == 0) {
      struct sockaddr_in6 a;
      memcpy(&a, addr, sizeof a);
      a.sin6_addr = in6addr_loopback;
      return real(fd, (const struct sockaddr*)&a, sizeof a);
    }
  }
  return real(fd, addr, len);
}
