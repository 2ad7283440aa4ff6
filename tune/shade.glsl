#version 300 es
// shade.glsl - the shading of method.md section 5, per pixel, from the
// normals n_0 .. n_B that exshade computed (src/shade_exaggerated.c,
// shade_toon.c, shade_cosine.c, shade_lambert.c are the kernels this
// mirrors).  colour.glsl follows it in the same program: its main()
// turns shade()'s c (and c' of the second light, for the 2D colour map)
// into what the page shows.
precision highp float;
precision highp int;
precision highp isampler2DArray;

#define MAX_SCALES 16
#define EPS 1e-3                  // the guard of the projected light

uniform isampler2DArray normals;  // layer j: n_2j and n_2j+1 at z = 1,
                                  // (nx, ny, nx', ny') * quant
uniform float quant;              // the scale of the integers (8191)
uniform int rows;                 // the raster's height (row 0 north)
uniform float z;                  // the z factor
uniform int method;               // 0 exaggerated, 1 toon, 2 cosine, 3 lambert
uniform int b;                    // scales used, 1 .. the page's
uniform float a;                  // the soft-toon gain
uniform float k[MAX_SCALES + 1];  // k_0 .. k_b (method.md section 5)
uniform vec3 light, light2;       // l, and the second light's l

// A normal at the z factor: normalize(z nx, z ny, nz) of the unit normal
// at 1, (nx, ny) = M (m_i blurs (-w zx, -w zy, w), linear in z in its
// first two components).
vec3 normal_of(vec2 m)
{
	float nz = sqrt(max(0.0, 1.0 - dot(m, m)));
	return normalize(vec3(z * m, nz));
}

// n_2j and n_2j+1 at P, (nx, ny, nx', ny').
vec4 pair(ivec2 p, int j)
{
	return vec4(texelFetch(normals, ivec3(p, j), 0)) * (1.0 / quant);
}

// Band i of eq. 5, from n_i (NI, with n_i . l in NIL) and n_{i+1}
// (NI1), for light l: k_i c_i added to SUM; NIL becomes n_{i+1} . l.
// For unit n_{i+1} and l, eq. 4's p_i = l - n_{i+1} (n_{i+1} . l) has
// |p_i|^2 = 1 - (n_{i+1} . l)^2 and n_i . p_i = n_i . l - (n_i . n_{i+1})
// (n_{i+1} . l): two dot products a band, n_i . l being the band
// before's n_{i+1} . l.
void band(vec3 ni, vec3 ni1, vec3 l, float ki, inout float nil,
          inout float sum)
{
	float s = dot(ni1, l);                              // n_{i+1} . l
	float nip = nil - dot(ni, ni1) * s;                 // n_i . p_i, eq. 4
	float pp = max(0.0, 1.0 - s * s);                   // |p_i|^2
	// c_i = clamp(a (n_i . lhat)), lhat = p_i / sqrt(|p_i|^2 + eps^2)
	float ci = clamp(a * nip * inversesqrt(pp + EPS * EPS), -1.0, 1.0);  // eq. 3
	sum += ki * ci;
	nil = s;
}

// c for light l: method.md section 5, line for line.  The normals are
// read two scales a texel (half the fetches of one a texel: software
// WebGL spends much of a frame on them), bands 2j and 2j + 1 from the
// texels j and j + 1.
float shade(ivec2 p, vec3 l)
{
	vec4 t = pair(p, 0);
	vec3 ni = normal_of(t.xy);
	float nil = dot(ni, l);                              // n_i . l
	if (method == 1)                          // toon, paper eq. 2
		return 0.5 + 0.5 * clamp(a * nil, -1.0, 1.0);
	if (method == 2)                          // cosine, paper eq. 1
		return clamp(0.5 + 0.5 * nil, 0.0, 1.0);
	if (method == 3)                          // lambert, gdaldem
		return max(0.0, nil);
	// exaggerated, paper eqs. 3-5
	float sum = 0.0;
	vec3 n;
	for (int j = 0; 2 * j < MAX_SCALES; j++) {
		int i = 2 * j;
		if (i >= b)
			break;
		n = normal_of(t.zw);
		band(ni, n, l, k[i], nil, sum);
		ni = n;
		if (i + 1 >= b)
			break;
		t = pair(p, j + 1);
		n = normal_of(t.xy);
		band(ni, n, l, k[i + 1], nil, sum);
		ni = n;
	}
	return clamp(0.5 + 0.5 * (k[b] * nil + sum), 0.0, 1.0);  // eq. 5, n_b . l
}
