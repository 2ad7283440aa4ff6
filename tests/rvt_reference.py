#!/usr/bin/python3
"""RVT_py's own sky-view factor, openness, negative openness, slope,
hillshade and VAT of a DEM, written as Float32 GeoTIFFs (VAT also as its
8-bit render), for comparing exshade against the peer.

    RVT_PY=/path/to/RVT_py tests/rvt_reference.py DEM OUTDIR \\
        [--res S] [--radius R] [--directions N] [--noise L]

RVT_PY is a checkout of EarthObservation/RVT_py (its rvt/ package and
settings/); without it the script exits 77 (skip).  It needs numpy, scipy,
matplotlib and GDAL's Python bindings (Debian: python3-numpy python3-scipy
python3-matplotlib python3-gdal).

How RVT_py is called, as its own code does:
- svf and openness: rvt.vis.sky_view_factor(dem, resolution, ...); negative
  openness: the same on -dem (default.get_neg_opns).  Nodata is NaN before
  the call (RVT negates a numeric nodata with the heights).
- slope: vis.slope_aspect in degrees; hillshade: vis.hillshade at 315, 35.
- VAT: blend.BlenderCombination from settings/blender_VAT.json with the
  "general" terrain of settings/default_terrains_settings.json applied, as
  VAT_combined.py renders it; 8-bit: vis.byte_scale(render, 0, 1).
Pixels are square of size --res (default: the geotransform's x size), as
RVT_py takes them.
"""
import argparse
import os
import sys
import warnings

rvt_path = os.environ.get("RVT_PY")
if not rvt_path:
    print("RVT_PY is not set (a checkout of RVT_py): skipped")
    sys.exit(77)
sys.path.insert(0, rvt_path)

import numpy as np  # noqa: E402
from osgeo import gdal  # noqa: E402
import rvt.blend  # noqa: E402
import rvt.default  # noqa: E402
import rvt.vis  # noqa: E402

gdal.UseExceptions()


def read(path):
    ds = gdal.Open(path)
    band = ds.GetRasterBand(1)
    z = band.ReadAsArray().astype(np.float32)
    nodata = band.GetNoDataValue()
    if nodata is not None:
        z[z == np.float32(nodata)] = np.nan
    return ds, z


def write(src, path, a, gdal_type):
    drv = gdal.GetDriverByName("GTiff")
    ds = drv.Create(path, a.shape[1], a.shape[0], 1, gdal_type)
    ds.SetGeoTransform(src.GetGeoTransform())
    ds.SetProjection(src.GetProjection())
    band = ds.GetRasterBand(1)
    if gdal_type == gdal.GDT_Float32:
        band.SetNoDataValue(float("nan"))
    band.WriteArray(a)
    ds = None


def vat(dem, res):
    comb = rvt.blend.BlenderCombination()
    comb.read_from_file(os.path.join(rvt_path, "settings", "blender_VAT.json"))
    terrains = rvt.blend.TerrainsSettings()
    terrains.read_from_file(os.path.join(rvt_path, "settings",
                                         "default_terrains_settings.json"))
    default = rvt.default.DefaultValues()
    terrains.select_terrain_settings_by_name("general").apply_terrain(
        default=default, combination=comb)
    comb.add_dem_arr(dem_arr=dem.copy(), dem_resolution=res)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        render = comb.render_all_images(default=default)
    return render, rvt.vis.byte_scale(render.copy(), c_min=0, c_max=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dem")
    ap.add_argument("outdir")
    ap.add_argument("--res", type=float)
    ap.add_argument("--radius", type=int, default=10)
    ap.add_argument("--directions", type=int, default=16)
    ap.add_argument("--noise", type=int, default=0)
    a = ap.parse_args()
    src, dem = read(a.dem)
    res = a.res or abs(src.GetGeoTransform()[1])
    os.makedirs(a.outdir, exist_ok=True)
    kw = dict(resolution=res, svf_n_dir=a.directions, svf_r_max=a.radius,
              svf_noise=a.noise)
    pos = rvt.vis.sky_view_factor(dem=dem.copy(), compute_svf=True,
                                  compute_opns=True, **kw)
    neg = rvt.vis.sky_view_factor(dem=-1 * dem, compute_svf=False,
                                  compute_opns=True, **kw)
    render, render8 = vat(dem, res)
    out = {
        "svf": pos["svf"], "openness": pos["opns"],
        "openness-negative": neg["opns"],
        "slope": rvt.vis.slope_aspect(dem=dem.copy(), resolution_x=res,
                                      resolution_y=res,
                                      output_units="degree")["slope"],
        "hillshade": rvt.vis.hillshade(dem=dem.copy(), resolution_x=res,
                                       resolution_y=res, sun_azimuth=315,
                                       sun_elevation=35),
        "vat": render,
    }
    for name, arr in out.items():
        write(src, os.path.join(a.outdir, name + ".tif"),
              arr.astype(np.float32), gdal.GDT_Float32)
    write(src, os.path.join(a.outdir, "vat-8bit.tif"), render8, gdal.GDT_Byte)


if __name__ == "__main__":
    main()
