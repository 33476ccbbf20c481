// Two doubles that one vector operation processes at once (GCC's generic vectors: SSE2 on x86-64). Every
// operation is IEEE per lane, rounded as the scalar operation would be, so a computation written lane-wise in
// the scalar code's order gives the scalar code's bits; two independent chains then share each division.
#pragma once

namespace rt {

typedef double DoublePair __attribute__((vector_size(16)));

inline DoublePair splat(double v) { return DoublePair{v, v}; }

} // namespace rt
