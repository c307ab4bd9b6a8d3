#pragma once
// Everything rigidbatch offers, in one include.
#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/so3.hpp"
#include "rigidbatch/soa.hpp"
