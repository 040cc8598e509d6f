#include "run/team.h"

#include <cstdlib>

namespace stokeslux {

void Team::abort(int status) {
  std::_Exit(status);
}

int Team::first_failure(int status, int& its_status) {
  // Each rank's status in its own slot: a maximum over ranks gathers them all.
  std::vector<std::int64_t> all(static_cast<std::size_t>(size()), 0);
  all[static_cast<std::size_t>(rank())] = status;
  max_all(all);
  for (std::size_t r = 0; r < all.size(); ++r)
    if (all[r] != 0) {
      its_status = static_cast<int>(all[r]);
      return static_cast<int>(r);
    }
  its_status = 0;
  return -1;
}

Team& solo_team() {
  static Team team;
  return team;
}

}  // namespace stokeslux
