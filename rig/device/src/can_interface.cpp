#include "rig/device/can_interface.hpp"

#include <net/if.h>  // before the linux/ headers: it defines IFF_* for both
#include <linux/can/netlink.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

namespace rig::device {

namespace {

std::string read_operstate(const std::string& name) {
  std::ifstream f("/sys/class/net/" + name + "/operstate");
  std::string s;
  if (!(f >> s)) return "unreadable";
  return s;
}

// Walks the attributes in [data, data + len), calling fn(type, payload, payload_len).
template <typename Fn>
void for_each_attr(const uint8_t* data, size_t len, Fn fn) {
  while (len >= sizeof(rtattr)) {
    rtattr a{};
    std::memcpy(&a, data, sizeof a);
    if (a.rta_len < sizeof(rtattr) || a.rta_len > len) return;
    fn(static_cast<uint16_t>(a.rta_type & NLA_TYPE_MASK), data + RTA_LENGTH(0), a.rta_len - RTA_LENGTH(0));
    const size_t step = RTA_ALIGN(a.rta_len);
    if (step >= len) return;
    data += step;
    len -= step;
  }
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

const char* to_string(CanState s) {
  switch (s) {
    case CanState::error_active: return "error-active";
    case CanState::error_warning: return "error-warning";
    case CanState::error_passive: return "error-passive";
    case CanState::bus_off: return "bus-off";
    case CanState::stopped: return "stopped";
    case CanState::sleeping: return "sleeping";
  }
  return "?";
}

static_assert(static_cast<int>(CanState::bus_off) == CAN_STATE_BUS_OFF);
static_assert(static_cast<int>(CanState::sleeping) == CAN_STATE_SLEEPING);

bool CanInterfaceStatus::usable() const { return problem().empty(); }

std::string CanInterfaceStatus::problem() const {
  if (!is_can())
    return name + " is not a CAN interface (link kind '" + (kind.empty() ? "none" : kind) + "')";
  if (!admin_up) return name + " is down (ip link set " + name + " up)";
  if (bus_off()) return name + " is bus-off (no ACK or wiring fault; restart it: ip link set " + name +
                        " type can restart-ms 100)";
  if (can_state == CanState::stopped) return name + " controller is stopped";
  if (can_state == CanState::sleeping) return name + " controller is sleeping";
  return "";
}

std::string CanInterfaceStatus::summary() const {
  std::string s = name + ": " + (admin_up ? "up" : "down") + ", kind " + (kind.empty() ? "none" : kind) +
                  ", operstate " + operstate + ", state ";
  s += can_state ? to_string(*can_state) : "not reported";
  return s;
}

std::optional<CanInterfaceStatus> read_can_interface(const std::string& name, std::string& error) {
  if (name.empty() || name.size() >= IFNAMSIZ) {
    error = "CAN interface '" + name + "': not a valid interface name";
    return std::nullopt;
  }
  const unsigned index = if_nametoindex(name.c_str());
  if (index == 0) {
    error = "CAN interface '" + name + "' does not exist (adapter unplugged, gs_usb not loaded, " +
            "or vcan not created: ip link add dev " + name + " type vcan)";
    return std::nullopt;
  }
  Fd sock{::socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE)};
  if (sock.fd < 0) {
    error = "CAN interface '" + name + "': netlink socket: " + std::strerror(errno);
    return std::nullopt;
  }
  struct {
    nlmsghdr h;
    ifinfomsg i;
  } req{};
  req.h.nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
  req.h.nlmsg_type = RTM_GETLINK;
  req.h.nlmsg_flags = NLM_F_REQUEST;
  req.h.nlmsg_seq = 1;
  req.i.ifi_family = AF_UNSPEC;
  req.i.ifi_index = static_cast<int>(index);
  sockaddr_nl kernel{};
  kernel.nl_family = AF_NETLINK;
  if (::sendto(sock.fd, &req, req.h.nlmsg_len, 0, reinterpret_cast<sockaddr*>(&kernel), sizeof kernel) < 0) {
    error = "CAN interface '" + name + "': netlink request: " + std::strerror(errno);
    return std::nullopt;
  }
  std::vector<uint8_t> buf(32768);
  const ssize_t got = ::recv(sock.fd, buf.data(), buf.size(), 0);
  if (got < static_cast<ssize_t>(NLMSG_LENGTH(sizeof(ifinfomsg)))) {
    error = "CAN interface '" + name + "': netlink reply: " + (got < 0 ? std::strerror(errno) : "short");
    return std::nullopt;
  }
  nlmsghdr h{};
  std::memcpy(&h, buf.data(), sizeof h);
  if (h.nlmsg_type == NLMSG_ERROR || h.nlmsg_type != RTM_NEWLINK || h.nlmsg_len > static_cast<size_t>(got)) {
    error = "CAN interface '" + name + "': netlink did not describe the link (it may have just gone away)";
    return std::nullopt;
  }
  ifinfomsg info{};
  std::memcpy(&info, buf.data() + NLMSG_LENGTH(0), sizeof info);
  CanInterfaceStatus st;
  st.name = name;
  st.index = info.ifi_index;
  st.admin_up = (info.ifi_flags & IFF_UP) != 0;
  st.running = (info.ifi_flags & IFF_RUNNING) != 0;
  st.operstate = read_operstate(name);
  const size_t attrs_at = NLMSG_LENGTH(sizeof(ifinfomsg));
  for_each_attr(buf.data() + attrs_at, h.nlmsg_len - attrs_at, [&](uint16_t type, const uint8_t* p, size_t n) {
    if (type != IFLA_LINKINFO) return;
    for_each_attr(p, n, [&](uint16_t t2, const uint8_t* p2, size_t n2) {
      if (t2 == IFLA_INFO_KIND) {
        st.kind.assign(reinterpret_cast<const char*>(p2), strnlen(reinterpret_cast<const char*>(p2), n2));
      } else if (t2 == IFLA_INFO_DATA) {
        for_each_attr(p2, n2, [&](uint16_t t3, const uint8_t* p3, size_t n3) {
          if (t3 != IFLA_CAN_STATE || n3 < sizeof(uint32_t)) return;
          uint32_t v = 0;
          std::memcpy(&v, p3, sizeof v);
          if (v <= static_cast<uint32_t>(CanState::sleeping)) st.can_state = static_cast<CanState>(v);
        });
      }
    });
  });
  return st;
}

}  // namespace rig::device
