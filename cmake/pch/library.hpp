// Precompiled for every library unit (WHEELLEG_PCH): third-party and standard headers only,
// never a wheelleg header, so a unit still has to include what it uses to build without PCH.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
