/* plan.h - the scales and weights of eq. 5 (method.md section 5). */
#ifndef PLAN_H
#define PLAN_H

#include "exshade.h"

/* b for a raster W x H pixels of the reference spacing on the ground
 * (method.md 3b): sigma_b about 1/16 of the smaller side, 2..13. */
int plan_default_scales(double w, double h, double sigma1);

/* sigma_i = sigma1 * 2^((i-1)/2) for i >= 1, sigma_0 = sigma1 / sqrt 2. */
double plan_sigma(int i, double sigma1);

/* k_i = K sigma_i^P / sum_{j=0..b} sigma_j^P into K_OUT[0..b], computed in
 * logarithms so that no power overflows. */
void plan_weights(int b, double sigma1, double power, double contrast,
                  double *k_out);

#endif
