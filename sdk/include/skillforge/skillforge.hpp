// Everything a plugin author needs.
#pragma once

#include "skillforge/error.hpp"
#include "skillforge/executor.hpp"
#include "skillforge/joints.hpp"
#include "skillforge/objective.hpp"
#include "skillforge/optimizer.hpp"
#include "skillforge/parameters.hpp"
#include "skillforge/plugin.hpp"
#include "skillforge/random.hpp"
#include "skillforge/search.hpp"
#include "skillforge/settings.hpp"
#include "skillforge/simulator.hpp"
#include "skillforge/skill.hpp"
#include "skillforge/version.hpp"
#include "skillforge/world.hpp"
