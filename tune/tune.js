// tune.js - the tuning page's script (see tune/README.md): reads the
// page's data, uploads the normals once, and re-shades them with
// shade.glsl whenever a setting moves.  Plain JavaScript, no library.
// Every text that comes from the input (file name, CRS) reaches the page
// through textContent only.
'use strict';

const meta = JSON.parse(document.getElementById('meta').textContent);
const W = meta.width, H = meta.height, B = meta.scales;
const $ = (id) => document.getElementById(id);
const t0 = performance.now();

// ---- settings: the URL fragment's names, the CLI's ranges ----

const NUMBER = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/;
// A page holds the normals of the light-based methods, or -m texture's t
// (meta.texture), which shades no light and no 2D map.
const ALL_METHODS = ['exaggerated', 'toon', 'cosine', 'lambert', 'texture'];
const ALL_MAPS = ['gray', 'gamma', 'gooch', 'duotone'];
const TEXTURE = meta.texture;
const METHODS = TEXTURE ? ['texture'] : ALL_METHODS.slice(0, 4);
const MAPS = TEXTURE ? ALL_MAPS.slice(0, 3) : ALL_MAPS;

function number(lo, hi, open) {
	return (text) => {
		if (!NUMBER.test(text))
			return [null, `'${text}' is not a number`];
		const v = Number(text);
		if (!isFinite(v))
			return [null, `'${text}' is not a finite number`];
		if (v < lo || v > hi || (open && v === lo))
			return [null, `${text} is out of range (${open ? 'above ' + lo : lo} to ${hi})`];
		return [v, null];
	};
}
function integer(lo, hi) {
	return (text) => {
		if (!/^[-+]?\d+$/.test(text))
			return [null, `'${text}' is not a whole number`];
		const v = Number(text);
		if (v < lo || v > hi)
			return [null, `${text} is out of range (${lo} to ${hi} on this page)`];
		return [v, null];
	};
}
function oneof(names) {
	return (text) => names.includes(text) ? [text, null]
		: [null, `'${text}' is not one of ${names.join(', ')}`];
}

// name, label, kind, slider range, parser, the CLI option, when it applies
const SETTINGS = [
	{ name: 'method', label: 'method', choices: METHODS, parse: oneof(METHODS) },
	{ name: 'az', label: 'azimuth', min: 0, max: 360, step: 1,
	  parse: number(-1e300, 1e300), uses: (s) => s.method !== 'texture' },
	{ name: 'alt', label: 'altitude', min: 0, max: 90, step: 0.5,
	  parse: number(0, 90), uses: (s) => s.method !== 'texture' },
	{ name: 'enhance', label: 'enhance E', min: -4, max: 10, step: 0.1,
	  parse: number(-20, 20), uses: (s) => s.method === 'texture' },
	{ name: 'a', label: 'gain a', min: 0, max: 100, step: 0.5,
	  parse: number(0, 1e9), uses: (s) => s.method === 'exaggerated' || s.method === 'toon' },
	{ name: 'p', label: 'power p', min: -3, max: 3, step: 0.05,
	  parse: number(-10, 10), uses: (s) => s.method === 'exaggerated' },
	{ name: 'contrast', label: 'contrast K', min: 0, max: 4, step: 0.05,
	  parse: number(0, 1e9), uses: (s) => s.method === 'exaggerated' },
	{ name: 'b', label: 'scales b', min: 1, max: B, step: 1,
	  parse: integer(1, B), uses: (s) => s.method === 'exaggerated' },
	{ name: 'z', label: 'z factor', min: 0.1, max: 10, step: 0.1,
	  parse: number(0, 1e300, true) },
	{ name: 'colormap', label: 'colour map', choices: MAPS, parse: oneof(MAPS) },
	{ name: 'gamma', label: 'gamma', min: 0.2, max: 5, step: 0.05,
	  parse: number(0, 1e6, true), uses: (s) => s.colormap === 'gamma' },
	{ name: 'az2', label: 'azimuth 2', min: 0, max: 360, step: 1,
	  parse: number(-1e300, 1e300), uses: (s) => s.colormap === 'duotone' },
];

const state = Object.assign({}, meta.start);
const messages = [];
let wantResult = false, bench = 0, probe = null;

// The fragment: #az=300&alt=40&...&result.  A value that is not valid
// leaves its setting at the page's default, and says why.
function readFragment() {
	const frag = decodeURIComponent(location.hash.replace(/^#/, ''));
	for (const item of frag.split('&')) {
		if (item === '')
			continue;
		const eq = item.indexOf('=');
		const name = eq < 0 ? item : item.slice(0, eq);
		const text = eq < 0 ? '' : item.slice(eq + 1);
		if (name === 'result' && eq < 0) {
			wantResult = true;
			continue;
		}
		if (name === 'probe') {        // the readout of page pixel X,Y
			const m = /^(\d+),(\d+)$/.exec(text);
			if (m)
				probe = [parseInt(m[1], 10), parseInt(m[2], 10)];
			else
				messages.push(`probe: '${text}' is not X,Y (page pixels)`);
			continue;
		}
		if (name === 'bench') {
			bench = Math.max(1, Math.min(1000, parseInt(text, 10) || 10));
			continue;
		}
		const s = SETTINGS.find((x) => x.name === name);
		if (!s) {
			messages.push(`${name}: no such setting (the fragment takes ${SETTINGS.map((x) => x.name).join(', ')}, result, probe)`);
			continue;
		}
		const [v, why] = s.parse(text);
		if (why !== null)
			messages.push(`${name}: ${why}; kept ${state[name]}`);
		else
			state[name] = v;
	}
}

// ---- the page's data ----

async function blob(id) {
	const el = $(id);
	const text = el.textContent;
	let bytes;
	try {
		bytes = await (await fetch('data:application/octet-stream;base64,' + text)).blob();
	} catch (e) {
		const bin = atob(text);
		const u = new Uint8Array(bin.length);
		for (let i = 0; i < bin.length; i++)
			u[i] = bin.charCodeAt(i);
		bytes = new Blob([u]);
	}
	const out = await new Response(bytes.stream().pipeThrough(
		new DecompressionStream('deflate'))).arrayBuffer();
	if (out.byteLength !== Number(el.dataset.bytes))
		throw new Error(`the page's data ${id} is damaged`);
	return new Uint8Array(out);
}

// One component plane from its zigzagged residuals (tune.c: predict):
// JPEG-LS's median predictor undone, into every second value of OUT.
function unpredict(bytes, off, out, at) {
	const n = W * H;
	const v = new Int16Array(n);
	for (let y = 0; y < H; y++)
		for (let x = 0; x < W; x++) {
			const i = y * W + x;
			const zz = bytes[off + i] | (bytes[off + n + i] << 8);
			const r = (zz >>> 1) ^ -(zz & 1);
			let p;
			if (x === 0)
				p = y > 0 ? v[i - W] : 0;
			else if (y === 0)
				p = v[i - 1];
			else {
				const a = v[i - 1], b = v[i - W], g = a + b - v[i - W - 1];
				const lo = a < b ? a : b, hi = a < b ? b : a;
				p = g < lo ? lo : g > hi ? hi : g;
			}
			v[i] = r + p;
		}
	for (let i = 0; i < n; i++)
		out[2 * i + at] = v[i];
}

let heights = null;

// Floats as tune.c's put_floats() writes them: each one's bits less those
// of the cell to its left (column 0: above), the four bytes plane by plane.
function floats(bytes) {
	const n = W * H, u = new Uint32Array(n);
	for (let i = 0; i < n; i++) {
		const r = bytes[i] | (bytes[n + i] << 8) | (bytes[2 * n + i] << 16) | (bytes[3 * n + i] << 24);
		u[i] = r + (i % W ? u[i - 1] : i ? u[i - W] : 0);
	}
	return new Float32Array(u.buffer);
}

// ---- WebGL2 ----

const canvas = $('canvas');
canvas.width = W;
canvas.height = H;
const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true,
	antialias: false, depth: false });
let pixelFbo;
const programs = new Map();  // by B, METHOD, TWO and Z1: the program and its uniforms

// A program of the vertex shader VS and the fragment shader made of the
// files FS, one after the other, after the version line and DEFINES.
function program(vs, fs, defines) {
	const p = gl.createProgram();
	for (const [type, text] of [
		[gl.VERTEX_SHADER, $(vs).textContent.trim()],
		[gl.FRAGMENT_SHADER, ['#version 300 es', defines,
			...fs.map((id) => $(id).textContent.trim())].join('\n')]]) {
		const s = gl.createShader(type);
		gl.shaderSource(s, text);
		gl.compileShader(s);
		if (!gl.getShaderParameter(s, gl.COMPILE_STATUS))
			throw new Error(`${type === gl.VERTEX_SHADER ? vs : fs.join('.glsl + ')}.glsl: ${gl.getShaderInfoLog(s)}`);
		gl.attachShader(p, s);
	}
	gl.linkProgram(p);
	if (!gl.getProgramParameter(p, gl.LINK_STATUS))
		throw new Error(`${fs.join('.glsl + ')}.glsl: ${gl.getProgramInfoLog(p)}`);
	return p;
}

// The normals as an RGBA32UI array texture, four scales a layer (in
// component c of layer j n_4j+c, x its low 16 bits, y its high: software
// WebGL fetches a 32-bit integer texel faster than a 16-bit one, and
// there are a quarter as many fetches as scales), and a 1 x 1 float
// target for the readout's c.
function setup(layers) {
	if (!gl.getExtension('EXT_color_buffer_float'))
		throw new Error('this browser\'s WebGL2 cannot render to float textures (EXT_color_buffer_float)');
	const normals = gl.createTexture(), texels = (B + 4) >> 2;
	gl.activeTexture(gl.TEXTURE0);
	gl.bindTexture(gl.TEXTURE_2D_ARRAY, normals);
	gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA32UI, W, H, texels);
	const data = new Uint32Array(4 * W * H);
	for (let j = 0; j < texels; j++) {
		for (let c = 0; c < 4; c++) {
			const n = layers[4 * j + c];
			for (let i = 0; i < W * H; i++)
				data[4 * i + c] = n ? (n[2 * i] & 0xffff) | (n[2 * i + 1] << 16) : 0;
		}
		gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, j, W, H, 1, gl.RGBA_INTEGER,
			gl.UNSIGNED_INT, data);
	}
	for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER])
		gl.texParameteri(gl.TEXTURE_2D_ARRAY, p, gl.NEAREST);
	pixelTarget();
}

// The 1 x 1 float target of the readout, and the program.
function pixelTarget() {
	const pixel = gl.createTexture();
	gl.activeTexture(gl.TEXTURE1);
	gl.bindTexture(gl.TEXTURE_2D, pixel);
	gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, 1, 1);
	pixelFbo = gl.createFramebuffer();
	gl.bindFramebuffer(gl.FRAMEBUFFER, pixelFbo);
	gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, pixel, 0);
	if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE)
		throw new Error('cannot render to a float texture');
	gl.bindFramebuffer(gl.FRAMEBUFFER, null);
	gl.bindVertexArray(gl.createVertexArray());
	shader();
}

// A texture page: t as a float texture on unit 2 (nodata as 1e30), and
// the readout's target.
function setupTexture(t) {
	if (!gl.getExtension('EXT_color_buffer_float'))
		throw new Error('this browser\'s WebGL2 cannot render to float textures (EXT_color_buffer_float)');
	const tex = gl.createTexture(), data = new Float32Array(W * H);
	for (let i = 0; i < W * H; i++)
		data[i] = isNaN(t[i]) ? 1e30 : t[i];
	gl.activeTexture(gl.TEXTURE2);
	gl.bindTexture(gl.TEXTURE_2D, tex);
	gl.texStorage2D(gl.TEXTURE_2D, 1, gl.R32F, W, H);
	gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, W, H, gl.RED, gl.FLOAT, data);
	for (const p of [gl.TEXTURE_MIN_FILTER, gl.TEXTURE_MAG_FILTER])
		gl.texParameteri(gl.TEXTURE_2D, p, gl.NEAREST);
	pixelTarget();
}

// The program for the current b, method and colour map (compiled the
// first time they meet), in use.
function shader() {
	const s = state, two = s.colormap === 'duotone' ? 1 : 0, z1 = s.z === 1 ? 1 : 0;
	const b = TEXTURE ? 0 : s.b;
	const m = ALL_METHODS.indexOf(s.method), key = `${b} ${m} ${two} ${z1}`;
	if (!programs.has(key)) {
		const p = program('quad', ['shade', 'colour'],
			`#define B ${b}\n#define METHOD ${m}\n#define TWO ${two}\n#define Z1 ${z1}`);
		const u = {};
		for (const n of ['normals', 'quant', 'rows', 'z', 'a', 'k', 'light',
		                 'light2', 'colormap', 'gamma', 'raw', 'origin',
		                 'tvalues', 'tgain', 'e2'])
			u[n] = gl.getUniformLocation(p, n);
		programs.set(key, { p, u });
	}
	const pr = programs.get(key);
	gl.useProgram(pr.p);
	return pr.u;
}

// l = (sin az cos alt, cos az cos alt, sin alt): method.md section 4
function lightOf(az, alt) {
	const a = az * Math.PI / 180, e = alt * Math.PI / 180;
	return [Math.sin(a) * Math.cos(e), Math.cos(a) * Math.cos(e), Math.sin(e)];
}

// k_i = K sigma_i^P / sum_j sigma_j^P, sigma_0 = sigma1 / sqrt 2,
// sigma_i = sigma1 2^((i-1)/2): src/plan.c, in logarithms likewise.
function weights(b, sigma1, power, contrast) {
	const lg = [];
	for (let i = 0; i <= b; i++)
		lg.push(power * Math.log(sigma1 * Math.pow(2, (i - 1) / 2)));
	const top = Math.max(...lg);
	const sum = lg.reduce((s, v) => s + Math.exp(v - top), 0);
	const k = new Float32Array(17);
	for (let i = 0; i <= b; i++)
		k[i] = contrast * Math.exp(lg[i] - top) / sum;
	return k;
}

// The settings into the program's uniforms; RAW: pixel (X, Y) as floats.
function uniformsOf(raw, x, y) {
	const s = state, us = shader(), u = (n) => us[n];
	gl.uniform1i(u('normals'), 0);
	gl.uniform1f(u('quant'), meta.quant);
	gl.uniform1i(u('rows'), H);
	gl.uniform1f(u('z'), s.z);
	gl.uniform1f(u('a'), s.a);
	gl.uniform1fv(u('k'), weights(s.b, meta.sigma, s.p, s.contrast));
	gl.uniform3fv(u('light'), lightOf(s.az, s.alt));
	gl.uniform3fv(u('light2'), lightOf(s.az2, s.alt));
	gl.uniform1i(u('colormap'), MAPS.indexOf(s.colormap));
	gl.uniform1f(u('gamma'), s.gamma);
	gl.uniform1i(u('raw'), raw ? 1 : 0);
	gl.uniform2i(u('origin'), x, y);
	if (TEXTURE) {
		gl.uniform1i(u('tvalues'), 2);
		gl.uniform1f(u('tgain'), Math.pow(s.z / meta.z0, meta.detail));
		gl.uniform1f(u('e2'), Math.pow(2, s.enhance / 2));
	}
}

// One pass: the shading and its colours straight into the canvas.
function draw() {
	gl.bindFramebuffer(gl.FRAMEBUFFER, null);
	gl.viewport(0, 0, W, H);
	uniformsOf(false, 0, 0);
	gl.drawArrays(gl.TRIANGLES, 0, 3);
	// One pixel read back: the frame is finished when this returns.
	const px = new Uint8Array(4);
	gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
}

// c and c' of page pixel (X, Y), row 0 north: the same shader, one
// fragment, into the float target.
function shadedAt(x, y) {
	const v = new Float32Array(4);
	gl.bindFramebuffer(gl.FRAMEBUFFER, pixelFbo);
	gl.viewport(0, 0, 1, 1);
	uniformsOf(true, x, y);
	gl.drawArrays(gl.TRIANGLES, 0, 3);
	gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, v);
	gl.bindFramebuffer(gl.FRAMEBUFFER, null);
	gl.viewport(0, 0, W, H);
	return v;
}

// ---- the PNG of what the page shows (for #result) ----

const CRC = new Uint32Array(256).map((_, n) => {
	let c = n;
	for (let k = 0; k < 8; k++)
		c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
	return c;
});
function crc32(bytes) {
	let c = 0xffffffff;
	for (const x of bytes)
		c = CRC[(c ^ x) & 0xff] ^ (c >>> 8);
	return (c ^ 0xffffffff) >>> 0;
}
function chunk(type, data) {
	const out = new Uint8Array(12 + data.length);
	const dv = new DataView(out.buffer);
	dv.setUint32(0, data.length);
	for (let i = 0; i < 4; i++)
		out[4 + i] = type.charCodeAt(i);
	out.set(data, 8);
	dv.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
	return out;
}
// Grey maps as one grey channel (the Byte output's values), colour maps
// as RGB; rows top (north) first.
async function pngDataURL() {
	const rgba = new Uint8Array(W * H * 4);
	gl.bindFramebuffer(gl.FRAMEBUFFER, null);
	gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, rgba);
	const grey = state.colormap === 'gray' || state.colormap === 'gamma';
	const ch = grey ? 1 : 3, stride = W * ch + 1;
	const raw = new Uint8Array(H * stride);
	for (let y = 0; y < H; y++) {
		const src = (H - 1 - y) * W * 4;     // WebGL's rows are bottom first
		for (let x = 0; x < W; x++)
			for (let c = 0; c < ch; c++)
				raw[y * stride + 1 + x * ch + c] = rgba[src + 4 * x + c];
	}
	const idat = new Uint8Array(await new Response(new Blob([raw]).stream()
		.pipeThrough(new CompressionStream('deflate'))).arrayBuffer());
	const ihdr = new Uint8Array(13);
	const dv = new DataView(ihdr.buffer);
	dv.setUint32(0, W);
	dv.setUint32(4, H);
	ihdr.set([8, grey ? 0 : 2, 0, 0, 0], 8);
	const png = new Blob([new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10]),
		chunk('IHDR', ihdr), chunk('IDAT', idat), chunk('IEND', new Uint8Array(0))],
		{ type: 'image/png' });
	return new Promise((ok) => {
		const r = new FileReader();
		r.onload = () => ok(r.result);
		r.readAsDataURL(png);
	});
}

// ---- the panel ----

const fmt = (v) => String(v);

function command() {
	const s = state, w = ['exshade', '-m', s.method];
	if (TEXTURE)
		w.push('--enhance', fmt(s.enhance));
	else
		w.push('-az', fmt(s.az), '-alt', fmt(s.alt));
	if (s.method === 'exaggerated' || s.method === 'toon')
		w.push('-a', fmt(s.a));
	if (s.method === 'exaggerated')
		w.push('-n', fmt(s.b), '-p', fmt(s.p), '--contrast', fmt(s.contrast));
	w.push('-z', fmt(s.z));
	if (s.colormap === 'gamma')
		w.push('--colormap', 'gamma', '--gamma', fmt(s.gamma));
	else if (s.colormap === 'gooch')
		w.push('--colormap', 'gooch');
	else if (s.colormap === 'duotone')
		w.push('--colormap2d', 'duotone', '-az2', fmt(s.az2));
	return w;
}

function fragment() {
	return SETTINGS.map((x) => `${x.name}=${state[x.name]}`).join('&');
}

function updatePanel() {
	for (const x of SETTINGS) {
		const r = x.row;
		r.classList.toggle('off', !!x.uses && !x.uses(state));
		if (x.choices) {
			r.querySelector('select').value = state[x.name];
		} else {
			if (document.activeElement !== r.num)
				r.num.value = state[x.name];
			r.range.value = Math.max(x.min, Math.min(x.max, state[x.name]));
		}
	}
	const c = command();
	const fixed = [meta.fixed, meta.window_opt].filter((x) => x).join(' ');
	$('command').textContent = [...c, fixed, meta.input_sh, meta.render_sh].join(' ');
	if (meta.mode === 'average') {
		const small = 'small.tif';
		$('average').textContent = `This page shows the DEM averaged down by area from ${meta.source_width} x ${meta.source_height} to ${W} x ${H} pixels, and shades it at that size; so does: gdalwarp -r average -ts ${W} ${H} ${meta.input_sh} ${small} && ${[...c, meta.fixed, small, meta.render_sh].join(' ')}`;
	}
	const size = meta.mode === 'window' ? meta.window_opt : `--tune-size ${meta.tune_size}`;
	$('again').textContent = ['exshade', '--tune', size, meta.fixed, ...c.slice(1), meta.input_sh, meta.page_sh].join(' ');
}

function buildPanel() {
	$('name').textContent = meta.input;
	const what = meta.mode === 'window'
		? `a window at full resolution: ${meta.window_opt} (${W} x ${H} pixels of ${meta.source_width} x ${meta.source_height})`
		: meta.mode === 'average'
		? `the whole DEM averaged down by area to ${W} x ${H} pixels (from ${meta.source_width} x ${meta.source_height})`
		: `the whole DEM at full resolution, ${W} x ${H} pixels`;
	$('what').textContent = `${what}; CRS ${meta.crs}; spacing ${meta.spacing}.`;
	const held = TEXTURE
		? `Texture shading's t at --detail ${meta.detail} (the tone and the z factor move live)`
		: `Smoothing --smooth ${meta.smooth}, --sigma ${meta.sigma}, ${B} scales held (b at most ${B})`;
	$('fixed').textContent = `${held}, ${meta.mode === 'window' ? 'window ' + meta.window_opt : 'the whole DEM'}${meta.fixed.includes(' -b ') ? ', band ' + meta.fixed.split(' -b ')[1].split(' ')[0] : ''}. To change them, make a new page:`;
	const box = $('controls');
	for (const x of SETTINGS) {
		const r = document.createElement('div');
		r.className = 'row';
		const label = document.createElement('label');
		label.textContent = x.label;
		r.append(label);
		if (x.choices) {
			const sel = document.createElement('select');
			for (const c of x.choices) {
				const o = document.createElement('option');
				o.value = o.textContent = c;
				sel.append(o);
			}
			sel.oninput = () => { state[x.name] = sel.value; changed(); };
			r.append(sel, document.createElement('span'));
		} else {
			const range = document.createElement('input');
			range.type = 'range';
			range.min = x.min;
			range.max = x.max;
			range.step = x.step;
			const num = document.createElement('input');
			num.type = 'number';
			num.step = 'any';
			range.oninput = () => { state[x.name] = Number(range.value); changed(); };
			num.onchange = () => {
				const [v, why] = x.parse(num.value.trim());
				if (why === null) {
					state[x.name] = v;
					changed();
				} else {
					showMessage(`${x.name}: ${why}`);
					num.value = state[x.name];
				}
			};
			r.range = range;
			r.num = num;
			r.append(range, num);
		}
		x.row = r;
		box.append(r);
	}
	$('copy').onclick = async () => {
		try {
			await navigator.clipboard.writeText($('command').textContent);
			$('copied').textContent = 'copied';
		} catch (e) {
			const sel = getSelection(), range = document.createRange();
			range.selectNodeContents($('command'));
			sel.removeAllRanges();
			sel.addRange(range);
			$('copied').textContent = document.execCommand('copy') ? 'copied' : 'selected: copy it with Ctrl+C';
		}
	};
	$('actual').onchange = () => $('view').classList.toggle('actual', $('actual').checked);
	canvas.onmousemove = (e) => readout(e);
}

function showMessage(text) {
	const d = document.createElement('div');
	d.textContent = text;
	$('messages').append(d);
}

let pending = false;
function changed() {
	updatePanel();
	history.replaceState(null, '', '#' + fragment());
	if (!pending) {
		pending = true;
		requestAnimationFrame(() => {
			pending = false;
			const t = performance.now();
			draw();
			$('timing').textContent = `re-shaded in ${(performance.now() - t).toFixed(1)} ms`;
		});
	}
}

function readout(e) {
	// the picture inside the element (object-fit: contain)
	const r = canvas.getBoundingClientRect();
	const f = Math.min(r.width / W, r.height / H);
	const x0 = r.left + (r.width - f * W) / 2, y0 = r.top + (r.height - f * H) / 2;
	readoutAt(Math.floor((e.clientX - x0) / f), Math.floor((e.clientY - y0) / f));
}

// What is under the cursor at page pixel (X, Y), row 0 north.
function readoutAt(x, y) {
	if (x < 0 || y < 0 || x >= W || y >= H) {
		$('readout').textContent = 'move over the image';
		return;
	}
	const h = heights[y * W + x];
	if (isNaN(h)) {
		$('readout').textContent = `pixel ${x}, ${y}: nodata`;
		return;
	}
	const v = shadedAt(x, y);
	let text = `pixel ${x}, ${y} (of the page): c = ${v[0].toFixed(4)}`;
	if (TEXTURE)
		text += `, t = ${Number(v[1].toPrecision(6))}`;
	else if (state.colormap === 'duotone')
		text += `, c' = ${v[1].toFixed(4)}`;
	text += `, height ${Number(h.toPrecision(6))}`;
	$('readout').textContent = text;
}

// ---- start ----

async function main() {
	readFragment();
	buildPanel();
	for (const m of messages)
		showMessage(m);
	updatePanel();
	if (!gl)
		throw new Error('this browser has no WebGL2');
	const td = performance.now();
	const ids = TEXTURE ? ['t'] : [...Array(B + 1).keys()].map((i) => 'n' + i);
	const parts = await Promise.all(ids.concat(['heights']).map(blob));
	const layers = [];
	for (let i = 0; i <= B && !TEXTURE; i++) {
		const l = new Int16Array(2 * W * H);
		unpredict(parts[i], 0, l, 0);
		unpredict(parts[i], 2 * W * H, l, 1);
		layers.push(l);
	}
	heights = floats(parts[parts.length - 1]);
	// A check of the decoding: the heights' range is the one exshade saw.
	let lo = Infinity, hi = -Infinity;
	for (const h of heights)
		if (!isNaN(h)) {
			lo = h < lo ? h : lo;
			hi = h > hi ? h : hi;
		}
	const near = (u, v) => Math.abs(u - v) <= 1e-4 * Math.max(1, Math.abs(v));
	if (lo <= hi && !(near(lo, meta.zmin) && near(hi, meta.zmax)))
		throw new Error(`the page's heights are damaged (${lo} to ${hi}, not ${meta.zmin} to ${meta.zmax})`);
	const decoded = performance.now() - td;
	if (TEXTURE)
		setupTexture(floats(parts[0]));
	else
		setup(layers);
	draw();
	const first = performance.now();   // since the page was opened
	const timing = { first_frame_ms: first, decode_ms: decoded };
	if (bench) {
		const times = [];
		for (let i = 0; i < bench; i++) {
			state.az = (state.az + 7) % 360;
			const t = performance.now();
			draw();
			times.push(performance.now() - t);
		}
		times.sort((x, y) => x - y);
		timing.reshade_ms_median = times[times.length >> 1];
		timing.reshade_ms_min = times[0];
		timing.reshade_ms_max = times[times.length - 1];
	}
	$('timing').textContent = `first frame ${first.toFixed(0)} ms after opening (data decoded in ${decoded.toFixed(0)} ms)`;
	$('timing').dataset.json = JSON.stringify(timing);
	if (probe)
		readoutAt(probe[0], probe[1]);
	if (wantResult)
		$('result').textContent = await pngDataURL();
}

main().catch((e) => {
	showMessage(String(e.message || e));
	if (wantResult)
		$('result').textContent = 'error: ' + (e.message || e);
});
