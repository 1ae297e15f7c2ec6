// Pisanka ornaments per fragment: the GLSL twin of src/core/Ornament.cpp (motifCovers and
// cellRandom; keep the two in step, kind by kind). ornamentColor() itself is generated for each
// pattern by src/render/OrnamentShader.cpp: one coverage per layer, in wax-resist order, with the
// motif's kind and parameters as constants, so that the compiler keeps only what it uses.
//
// Smooth edges (SMOOTH_ORNAMENT): every quantity of a motif is a dual number, vec3(value, d/dx,
// d/dy) with the derivatives in screen pixels, carried from dFdx and dFdy of (s, t) (taken by
// the caller, where control flow is uniform) through the motif's arithmetic. A motif's edge is
// then filtered from its distance to the pixel's centre against the pixel's footprint (fwidth:
// |d/dx| + |d/dy|, the width of a box filter's ramp across an edge); a line or dot thinner than
// a pixel is drawn a pixel wide and as much fainter, so that it fades instead of breaking into
// dashes. Without SMOOTH_ORNAMENT the derivatives are 0 and every coverage is 0 or 1: exactly
// core::motifCovers.
#define TAU 6.28318530717959

vec3 dconst(float c) { return vec3(c, 0.0, 0.0); }
vec3 dadd(vec3 a, float c) { return vec3(a.x + c, a.yz); }  // a + c for a constant c
vec3 dmul(vec3 a, vec3 b) { return vec3(a.x * b.x, a.x * b.yz + b.x * a.yz); }
vec3 ddiv(vec3 a, vec3 b) { return vec3(a.x / b.x, (a.yz * b.x - a.x * b.yz) / (b.x * b.x)); }
vec3 dabs(vec3 a) { return a.x < 0.0 ? -a : a; }
vec3 dfract(vec3 a) { return vec3(fract(a.x), a.yz); }
vec3 dsin(vec3 a) { return vec3(sin(a.x), cos(a.x) * a.yz); }
vec3 dcos(vec3 a) { return vec3(cos(a.x), -sin(a.x) * a.yz); }
vec3 dmin(vec3 a, vec3 b) { return a.x <= b.x ? a : b; }
vec3 dmax(vec3 a, vec3 b) { return a.x >= b.x ? a : b; }
// sqrt(a^2 + b^2), as the CPU computes it, with its derivative (0 at the centre).
vec3 dlength(vec3 a, vec3 b) {
    float r = sqrt(a.x * a.x + b.x * b.x);
    return vec3(r, r > 0.0 ? (a.x * a.yz + b.x * b.yz) / r : vec2(0.0));
}
vec3 datan(vec3 y, vec3 x) {
    float q = x.x * x.x + y.x * y.x;
    return vec3(atan(y.x, x.x), q > 0.0 ? (x.x * y.yz - y.x * x.yz) / q : vec2(0.0));
}

// The share of the pixel on the inside (d <= 0) of an edge at signed distance d.x.
float edgeCoverage(float d, float footprint) {
    return footprint > 0.0 ? clamp(0.5 - d / footprint, 0.0, 1.0) : (d <= 0.0 ? 1.0 : 0.0);
}
float footprintOf(vec3 d) { return abs(d.y) + abs(d.z); }
// A region d <= 0.
float solid(vec3 d) { return edgeCoverage(d.x, footprintOf(d)); }
// A stroke |u| <= halfWidth; thinner than a pixel, a pixel wide and as much fainter.
float stroke(vec3 u, float halfWidth) {
    float w = footprintOf(u), h = max(halfWidth, 0.5 * w);
    return h > 0.0 ? halfWidth / h * edgeCoverage(abs(u.x) - h, w) : 0.0;
}
// A disc r <= radius (r >= 0); smaller than a pixel, a pixel across and as much fainter (by area).
float disc(vec3 r, float radius) {
    float w = footprintOf(r), h = max(radius, 0.5 * w);
    return h > 0.0 ? (radius / h) * (radius / h) * edgeCoverage(r.x - h, w) : 0.0;
}

vec3 turnsFromNearest(vec3 t, float count, float phase) {
    return dadd(dfract(dadd(dadd(t * count, -phase), 0.5)), -0.5) / count;
}
vec3 turnsToNearest(vec3 t, float count, float phase) { return dabs(turnsFromNearest(t, count, phase)); }
vec3 triangleWave(vec3 x) { return dadd(-4.0 * dabs(dadd(dfract(x), -0.5)), 1.0); }

vec3 segmentDistance(vec3 px, vec3 py, vec2 a, vec2 b) {
    vec2 ab = b - a;
    vec3 apx = dadd(px, -a.x), apy = dadd(py, -a.y);
    vec3 h = (apx * ab.x + apy * ab.y) / (ab.x * ab.x + ab.y * ab.y);
    h = h.x <= 0.0 ? dconst(0.0) : h.x >= 1.0 ? dconst(1.0) : h;
    return dlength(apx - h * ab.x, apy - h * ab.y);
}

const vec2 MEANDER[14] = vec2[14](vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 1.0), vec2(0.0, 1.0),
                                  vec2(0.8, 1.0), vec2(0.8, 1.0), vec2(0.8, 0.35), vec2(0.8, 0.35), vec2(0.35, 0.35),
                                  vec2(0.35, 0.35), vec2(0.35, 0.65), vec2(1.0, 0.0), vec2(1.0, 1.0));

uint hash(uint x) {
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

float cellRandom(uint i, uint j, uint seed) { return float(hash(i ^ hash(j ^ hash(seed))) >> 8u) / 16777216.0; }

// The share of the pixel at (s, t) (duals) the motif covers; L: the egg's length along its axis.
float motifCoverage(int kind, vec4 p, vec4 e, vec3 s, vec3 t, float rho, float L) {
    if (kind == 1) return stroke(dadd(s, -p.x), p.y);
    if (kind == 2) return solid(dmax(dadd(-s, p.z), dadd(s, -p.w))) * stroke(turnsFromNearest(t, p.x, 0.0), p.y);
    if (kind == 3) return stroke(s - dadd(p.y * triangleWave(t * p.z), p.x), p.w);
    if (kind == 6) return stroke(s - dadd(p.y * dsin(TAU * t * p.z), p.x), p.w);
    if (kind == 4) {
        vec3 ds = (dadd(s, -p.x)) * L;
        vec3 dt = turnsFromNearest(t, p.y, p.w) * TAU * rho;
        return disc(dlength(ds, dt), p.z);
    }
    if (kind == 5) {
        vec3 across = 2.0 * turnsToNearest(t, p.z, p.w + 0.5) * p.z;
        vec3 along = (dadd(s, -p.x)) / p.y;
        return solid(dmax(-along, along - (dconst(1.0) - across)));
    }
    if (kind == 7) {
        vec2 cell = vec2(TAU * rho / p.z, p.y * L);
        vec3 qx = dfract(t * p.z) * cell.x, qy = dadd(s, -(p.x - 0.5 * p.y)) * L;
        vec3 d = dconst(1e30);
        for (int k = 0; k < 14; k += 2) d = dmin(d, segmentDistance(qx, qy, MEANDER[k] * cell, MEANDER[k + 1] * cell));
        return stroke(d, p.w);
    }
    if (kind == 8 || kind == 9) {
        float phase = kind == 8 ? e.y : e.x;
        vec3 dx = turnsFromNearest(t, p.y, phase) * TAU * rho, dy = (dadd(s, -p.x)) * L;
        vec3 r = dlength(dx, dy), a = datan(dy, dx);
        vec3 lobe = dabs(dcos(0.5 * p.w * a));
        vec3 reach = kind == 8 ? dconst(e.x) + (1.0 - e.x) * dmul(dmul(lobe, lobe), lobe) : dmax(lobe, dconst(e.y));
        return reach.x > 0.0 ? disc(ddiv(r, reach), p.z) : 0.0;
    }
    if (kind == 10) {
        vec3 dx = dabs(turnsFromNearest(t, p.z, e.x)) * TAU * rho, dy = (dadd(s, -p.x)) * L;
        float along = solid(dmax(-dy, dy - dconst((p.y - p.x) * L)));
        float stem = stroke(dx, p.w);
        // Needles at 45 degrees, pointing along the branch: q is constant along each.
        vec3 q = dy - dx;
        float needle = solid(dx - dconst(e.y)) * solid(-q) * stroke(q - dconst(e.z * round(q.x / e.z)), 1.41421356 * p.w);
        return along * max(stem, needle);
    }
    if (kind == 11) {
        vec3 v = (dadd(s, -p.x)) / (p.y - p.x);
        if (v.x >= 1.0 && footprintOf(v) == 0.0) return 0.0;  // sharp: [0, 1), as the CPU
        float inside = solid(dmax(-v, v - dconst(1.0)));
        vec3 u = dfract(t) * p.z, w = v * e.y;
        float i = floor(u.x), j = floor(w.x);
        uint seed = uint(e.x);
        float cu = i + 0.2 + 0.6 * cellRandom(uint(i), uint(j), seed);
        float cv = j + 0.2 + 0.6 * cellRandom(uint(i), uint(j), seed + 1u);
        vec3 dx = (u - dconst(cu)) * TAU * rho / p.z, dy = (w - dconst(cv)) * (p.y - p.x) * L / e.y;
        return inside * disc(dlength(dx, dy), p.w);
    }
    return 0.0;
}
