// shade.glsl - the shading of method.md section 5, per pixel, from the
// normals n_0 .. n_B that exshade computed (src/shade_exaggerated.c,
// shade_toon.c, shade_cosine.c, shade_lambert.c are the kernels this
// mirrors).  colour.glsl follows it in the same program: its main()
// turns shade()'s c (and c' of the second light, for the 2D colour map)
// into what the page shows.
//
// tune.js puts "#version 300 es" and four constants before it, and
// compiles one program for each combination it meets: B, the scales
// used (1 .. the page's), METHOD (0 exaggerated, 1 toon, 2 cosine, 3
// lambert, 4 texture), TWO (1 when c' is wanted) and Z1 (1 when the z
// factor is 1, so that the normals need no normalising).  A texture
// page has no normals: t itself, and shade_texture() its tone.  With them constant the loop
// has a known length and no branch is left: software WebGL (SwiftShader)
// draws a frame a sixth faster so.
precision highp float;
precision highp int;
precision highp usampler2DArray;

#define MAX_SCALES 16
#define EPS 1e-3                  // the guard of the projected light

uniform usampler2DArray normals;  // layer j: n_4j .. n_4j+3 at z = 1, a
                                  // component each: (nx, ny) * quant as
                                  // its low and high int16
uniform float quant;              // the scale of the integers (8191)
uniform int rows;                 // the raster's height (row 0 north)
uniform float z;                  // the z factor
uniform float a;                  // the soft-toon gain
uniform float k[MAX_SCALES + 1];  // k_0 .. k_b (method.md section 5)
uniform vec3 light, light2;       // l, and the second light's l

// The lights' values: c alone, or (c, c') computed together, from the
// same normals.
#if TWO
#define LV vec2
#define LDOT(n) vec2(dot(n, light), dot(n, light2))
#else
#define LV float
#define LDOT(n) dot(n, light)
#endif

// The texel of n_4j .. n_4j+3 at P, as stored.  A 32-bit integer texel
// costs SwiftShader less to fetch than a 16-bit one, and four normals in
// one mean fewer fetches, which take a third of a frame.
uvec4 texel(ivec2 p, int j)
{
	return texelFetch(normals, ivec3(p, j), 0);
}

// A normal at the z factor: normalize(z nx, z ny, nz) of the unit normal
// n at 1, whose (nx, ny) * quant are V's low and high int16 (m_i blurs
// (-w zx, -w zy, w), linear in z in its first two components).  With
// nz^2 = 1 - |(nx, ny)|^2, |(z nx, z ny, nz)|^2 = 1 + (z^2 - 1)
// |(nx, ny)|^2; at z = 1 n itself.
vec3 normal_of(uint v)
{
	vec2 m = vec2(int(v << 16u) >> 16, int(v) >> 16) * (1.0 / quant);
	float mm = dot(m, m);
	float nz = sqrt(max(0.0, 1.0 - mm));
#if Z1
	return vec3(m, nz);
#else
	return vec3(z * m, nz) * inversesqrt(1.0 + (z * z - 1.0) * mm);
#endif
}

// Band i of eq. 5, from n_i (NI, with n_i . l in NIL) and n_{i+1}
// (NI1): k_i c_i added to SUM, for each light; NIL becomes n_{i+1} . l.
// For unit n_{i+1} and l, eq. 4's p_i = l - n_{i+1} (n_{i+1} . l) has
// |p_i|^2 = 1 - (n_{i+1} . l)^2 and n_i . p_i = n_i . l - (n_i . n_{i+1})
// (n_{i+1} . l): two dot products a band, n_i . l being the band
// before's n_{i+1} . l.
void band(vec3 ni, vec3 ni1, float ki, inout LV nil, inout LV sum)
{
	LV s = LDOT(ni1);                                   // n_{i+1} . l
	LV nip = nil - dot(ni, ni1) * s;                    // n_i . p_i, eq. 4
	LV pp = max(LV(0.0), 1.0 - s * s);                  // |p_i|^2
	// c_i = clamp(a (n_i . lhat)), lhat = p_i / sqrt(|p_i|^2 + eps^2)
	LV ci = clamp(a * nip * inversesqrt(pp + EPS * EPS), -1.0, 1.0);  // eq. 3
	sum += ki * ci;
	nil = s;
}

// c (and c') at P, whose first texel is T: method.md section 5, line
// for line.  Bands 4j .. 4j + 3 from the texels j and j + 1.
LV shade(ivec2 p, uvec4 t)
{
	vec3 ni = normal_of(t.x);
	LV nil = LDOT(ni);                                  // n_i . l
#if METHOD == 1                                     // toon, paper eq. 2
	return 0.5 + 0.5 * clamp(a * nil, -1.0, 1.0);
#elif METHOD == 2                                   // cosine, paper eq. 1
	return clamp(0.5 + 0.5 * nil, 0.0, 1.0);
#elif METHOD == 3                                   // lambert, gdaldem
	return max(LV(0.0), nil);
#else                                               // exaggerated, eqs. 3-5
	LV sum = LV(0.0);
	vec3 n;
	for (int j = 0; 4 * j < B; j++) {
		int i = 4 * j;
		n = normal_of(t.y);
		band(ni, n, k[i], nil, sum);
		ni = n;
		if (i + 1 >= B)
			break;
		n = normal_of(t.z);
		band(ni, n, k[i + 1], nil, sum);
		ni = n;
		if (i + 2 >= B)
			break;
		n = normal_of(t.w);
		band(ni, n, k[i + 2], nil, sum);
		ni = n;
		if (i + 3 >= B)
			break;
		t = texel(p, j + 1);
		n = normal_of(t.x);
		band(ni, n, k[i + 3], nil, sum);
		ni = n;
	}
	return clamp(0.5 + 0.5 * (k[B] * nil + sum), 0.0, 1.0);  // eq. 5, n_b . l
#endif
}

// -m texture (src/lib/texture.c's tone): c = 1/2 + 1/2 tanh(t 2^(E/2 -
// 1)) in its logistic form 1 / (1 + e^(-2^(E/2) t)), as exshade computes
// it, with t at the page's z factor F: t0 (F / F0)^alpha, t0 the page's
// (at F0).
uniform highp sampler2D tvalues;  // t0, nodata above 1e29
uniform float tgain;              // (F / F0)^alpha
uniform float e2;                 // 2^(E/2)

// t at P, or above 1e29 at nodata.
float texture_t(ivec2 p)
{
	float t0 = texelFetch(tvalues, p, 0).r;
	return t0 > 1e29 ? t0 : t0 * tgain;
}

float shade_texture(float t)
{
	return 1.0 / (1.0 + exp(-e2 * t));
}
