#pragma once
/// \file
/// \brief Umbrella header of the DEM area (rigid bodies, contact laws, walls, impact force).
#include "sphdem/dem/body.hpp"
#include "sphdem/dem/contact_input.hpp"
#include "sphdem/dem/damping.hpp"
#include "sphdem/dem/friction.hpp"
#include "sphdem/dem/hertz_mindlin.hpp"
#include "sphdem/dem/linear_spring_dashpot.hpp"
#include "sphdem/dem/no_contact.hpp"
#include "sphdem/dem/primitives.hpp"
#include "sphdem/dem/quaternion.hpp"
#include "sphdem/dem/rigid_body_system.hpp"
#include "sphdem/dem/wall.hpp"
