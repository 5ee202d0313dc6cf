#pragma once
/// \file
/// \brief Umbrella header of the SPH soil solver (include/sphdem/soil/).
#include "sphdem/soil/boundary.hpp"
#include "sphdem/soil/column.hpp"
#include "sphdem/soil/drucker_prager.hpp"
#include "sphdem/soil/initial_stress.hpp"
#include "sphdem/soil/linear_elastic.hpp"
#include "sphdem/soil/options.hpp"
#include "sphdem/soil/softening.hpp"
#include "sphdem/soil/solver.hpp"
#include "sphdem/soil/stage_timer.hpp"
#include "sphdem/soil/stress.hpp"
#include "sphdem/soil/time_step.hpp"
