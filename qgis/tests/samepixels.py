#!/usr/bin/python3
"""samepixels A B: exit 0 when the rasters A and B hold the same pixels,
bit for bit, in every band (NaN equal to NaN), with the same size, band
count, data types, nodata values, geotransform and CRS; else print the
first difference and exit 1.  (tests/rastercmp compares band 1 by value;
the colour outputs have three bands or four.)"""

import sys

import numpy as np
from osgeo import gdal

gdal.UseExceptions()


def main(a_path, b_path):
    a, b = gdal.Open(a_path), gdal.Open(b_path)
    checks = [
        ('size', (a.RasterXSize, a.RasterYSize), (b.RasterXSize, b.RasterYSize)),
        ('bands', a.RasterCount, b.RasterCount),
        ('geotransform', a.GetGeoTransform(), b.GetGeoTransform()),
        ('CRS', a.GetProjection(), b.GetProjection()),
    ]
    for name, x, y in checks:
        if x != y:
            print('{}: {} != {}'.format(name, x, y))
            return 1
    for i in range(1, a.RasterCount + 1):
        ba, bb = a.GetRasterBand(i), b.GetRasterBand(i)
        if ba.DataType != bb.DataType:
            print('band {}: type {} != {}'.format(i, gdal.GetDataTypeName(ba.DataType),
                                                 gdal.GetDataTypeName(bb.DataType)))
            return 1
        if ba.GetNoDataValue() != bb.GetNoDataValue() and not (
                ba.GetNoDataValue() != ba.GetNoDataValue() and
                bb.GetNoDataValue() != bb.GetNoDataValue()):
            print('band {}: nodata {} != {}'.format(i, ba.GetNoDataValue(), bb.GetNoDataValue()))
            return 1
        if ba.GetColorInterpretation() != bb.GetColorInterpretation():
            print('band {}: colour interpretation differs'.format(i))
            return 1
        va, vb = ba.ReadAsArray(), bb.ReadAsArray()
        if va.tobytes() != vb.tobytes():
            diff = np.argwhere(~((va == vb) | (np.isnan(va) & np.isnan(vb)))
                               if va.dtype.kind == 'f' else va != vb)
            if len(diff):
                r, c = diff[0]
                print('band {}: {} cells differ, first at row {} col {}: {} != {}'.format(
                    i, len(diff), r, c, va[r, c], vb[r, c]))
                return 1
    print('same: {} band(s) of {} x {}'.format(a.RasterCount, a.RasterXSize, a.RasterYSize))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1], sys.argv[2]))
