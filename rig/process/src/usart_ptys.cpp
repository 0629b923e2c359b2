#include "usart_ptys.hpp"

namespace rig::process {

bool open_usart_ptys(const std::vector<UsartSpec>& usarts, std::array<std::unique_ptr<PtyPair>, 6>& ptys,
                     std::vector<std::string>& argv, const std::string& prefix, std::string& error) {
  for (const UsartSpec& u : usarts) {
    if (u.usart < 1 || u.usart > 6 || ptys[u.usart - 1]) {
      error = prefix + "USART " + std::to_string(u.usart) + " is out of range or given twice";
      return false;
    }
    std::string why;
    ptys[u.usart - 1] = PtyPair::open(why);
    if (!ptys[u.usart - 1]) {
      error = prefix + why;
      return false;
    }
    argv.push_back("--usart" + std::to_string(u.usart) + "=" + ptys[u.usart - 1]->slave_path() + ":" +
                   std::to_string(u.baud));
  }
  return true;
}

}  // namespace rig::process
