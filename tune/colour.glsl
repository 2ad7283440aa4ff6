// colour.glsl - the main() of the one program that shade.glsl begins:
// c (and c') to what the page shows, each value as the Byte exshade
// writes (method.md sections 6 and 7; src/output.c, src/colormap.c,
// src/colormap2d.c): grey maps as 1 + round(254 v), colour maps as
// round(255 v) per component; nodata transparent.  With RAW, one pixel
// (ORIGIN) as the floats (c, c', 1, 0), for the readout under the cursor
// (for texture shading, (c, t, 1, 0)).

uniform int colormap;             // 0 gray, 1 gamma, 2 gooch, 3 duotone
uniform float gamma;
uniform bool raw;                 // the floats of pixel ORIGIN
uniform ivec2 origin;

out vec4 colour;

// A grey level as exshade's Byte output, and a colour component.
float grey_byte(float v) { return (1.0 + floor(254.0 * v + 0.5)) / 255.0; }
vec3 colour_byte(vec3 v) { return floor(255.0 * clamp(v, 0.0, 1.0) + 0.5) / 255.0; }

void main()
{
	ivec2 p = raw ? origin
	              : ivec2(int(gl_FragCoord.x), rows - 1 - int(gl_FragCoord.y));
#if METHOD == 4
	float tv = texture_t(p);
	if (tv > 1e29) {                                  // nodata
		colour = vec4(0.0);
		return;
	}
	float c = shade_texture(tv), c2 = tv;             // c' holds t (readout)
#else
	uvec4 t = texel(p, 0);
	if ((t.x & 0xffffu) == 0x8000u) {                 // nodata: n_0.x -32768
		colour = vec4(0.0);
		return;
	}
#if TWO
	vec2 cc = shade(p, t);
	float c = cc.x, c2 = cc.y;
#else
	float c = shade(p, t), c2 = 0.0;
#endif
#endif
	if (raw) {
		colour = vec4(c, c2, 1.0, 0.0);
		return;
	}
	c = clamp(c, 0.0, 1.0);
	c2 = clamp(c2, 0.0, 1.0);
	vec3 rgb;
	if (colormap == 0) {                     // gray
		rgb = vec3(grey_byte(c));
	} else if (colormap == 1) {              // gamma: c^(1/G), grey
		rgb = vec3(grey_byte(pow(c, 1.0 / gamma)));
	} else if (colormap == 2) {              // gooch: cool to warm
		rgb = colour_byte((1.0 - c) * vec3(0.16, 0.16, 0.56) +
		                  c * vec3(0.88, 0.88, 0.48));
	} else {                                 // duotone: c along x, c' along y
		vec3 r0 = mix(vec3(0.0), vec3(1.0, 0.5, 0.0), c);     // c' = 0
		vec3 r1 = mix(vec3(0.0, 0.5, 1.0), vec3(1.0), c);     // c' = 1
		rgb = colour_byte(mix(r0, r1, c2));
	}
	colour = vec4(rgb, 1.0);
}
