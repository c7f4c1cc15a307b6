#pragma once
// A fixture, never compiled: dlm/text must not include a map. The include
// check must fail on this tree (the test that runs it expects the failure).
#include "maps/scenario.h"
