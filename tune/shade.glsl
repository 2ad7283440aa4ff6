#version 300 es
// shade.glsl - the shading of method.md section 5, per pixel, from the
// normals n_0 .. n_B that exshade computed (src/shade_exaggerated.c,
// shade_toon.c, shade_cosine.c, shade_lambert.c are the kernels this
// mirrors).  Output: (c, c', 1, 0) for the two lights, (0, 0, 0, 0) at
// nodata; c' only for the 2D colour map.
precision highp float;
precision highp int;
precision highp isampler2DArray;

#define MAX_SCALES 16
#define EPS 1e-3                  // the guard of the projected light

uniform isampler2DArray normals;  // layer i: n_i at z = 1, (nx, ny) * quant
uniform float quant;              // the scale of the integers (8191)
uniform int rows;                 // the raster's height (row 0 north)
uniform float z;                  // the z factor
uniform int method;               // 0 exaggerated, 1 toon, 2 cosine, 3 lambert
uniform int b;                    // scales used, 1 .. the page's
uniform float a;                  // the soft-toon gain
uniform float k[MAX_SCALES + 1];  // k_0 .. k_b (method.md section 5)
uniform vec3 light, light2;       // l, and the second light's l
uniform bool two;                 // whether c' is wanted

out vec4 result;

// n_i at the z factor: normalize(z nx, z ny, nz) of the unit normal at 1
// (m_i blurs (-w zx, -w zy, w), linear in z in its first two components).
vec3 normal_at(ivec2 p, int i)
{
	vec2 m = vec2(texelFetch(normals, ivec3(p, i), 0).xy) * (1.0 / quant);
	float nz = sqrt(max(0.0, 1.0 - dot(m, m)));
	return normalize(vec3(z * m, nz));
}

// c for light l: method.md section 5, line for line.
float shade(ivec2 p, vec3 l)
{
	vec3 n0 = normal_at(p, 0);
	if (method == 1)                          // toon, paper eq. 2
		return 0.5 + 0.5 * clamp(a * dot(n0, l), -1.0, 1.0);
	if (method == 2)                          // cosine, paper eq. 1
		return clamp(0.5 + 0.5 * dot(n0, l), 0.0, 1.0);
	if (method == 3)                          // lambert, gdaldem
		return max(0.0, dot(n0, l));
	// exaggerated, paper eqs. 3-5.  For unit n_{i+1} and l, eq. 4's
	// p_i = l - n_{i+1} (n_{i+1} . l) has |p_i|^2 = 1 - (n_{i+1} . l)^2 and
	// n_i . p_i = n_i . l - (n_i . n_{i+1}) (n_{i+1} . l): two dot products
	// a band, n_i . l being the band before's n_{i+1} . l.
	float sum = 0.0;
	vec3 ni = n0;
	float nil = dot(n0, l);                                 // n_i . l
	for (int i = 0; i < MAX_SCALES; i++) {
		if (i >= b)
			break;
		vec3 ni1 = normal_at(p, i + 1);
		float s = dot(ni1, l);                              // n_{i+1} . l
		float nip = nil - dot(ni, ni1) * s;                 // n_i . p_i, eq. 4
		float pp = max(0.0, 1.0 - s * s);                   // |p_i|^2
		// c_i = clamp(a (n_i . lhat)), lhat = p_i / sqrt(|p_i|^2 + eps^2)
		float ci = clamp(a * nip * inversesqrt(pp + EPS * EPS), -1.0, 1.0);  // eq. 3
		sum += k[i] * ci;
		ni = ni1;
		nil = s;
	}
	return clamp(0.5 + 0.5 * (k[b] * nil + sum), 0.0, 1.0);  // eq. 5, n_b . l
}

void main()
{
	ivec2 p = ivec2(int(gl_FragCoord.x), rows - 1 - int(gl_FragCoord.y));
	if (texelFetch(normals, ivec3(p, 0), 0).x == -32768) {   // nodata
		result = vec4(0.0);
		return;
	}
	result = vec4(shade(p, light), two ? shade(p, light2) : 0.0, 1.0, 0.0);
}
