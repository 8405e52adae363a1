// Box2D's profiling timers, switched off.
//
// b2World::Step and b2Island::Solve time their phases for b2World::GetProfile, which this
// product never reads: every step constructs or resets a b2Timer and reads it several times per
// island, each a gettimeofday call. perf put 15% of a step there on the paper's scene. Debian's
// libbox2d is a shared library whose calls to b2Timer go through the PLT, so the definitions
// below, linked into every executable of the project (core/CMakeLists.txt adds this file to each
// target that links stickslip_core), take the place of the library's own at load time: the
// standard ELF symbol interposition. The physics does not read them; the profile reads 0.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const { return 0.0f; }
