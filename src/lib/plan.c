/* plan.c - scales and weights (method.md section 5). */
#include <math.h>

#include "plan.h"

int plan_default_scales(double w, double h, double sigma1)
{
	double side = w < h ? w : h;
	/* sigma_b = sigma1 2^((b-1)/2) = side / 16 */
	double b = 1.0 + 2.0 * log2(side / (16.0 * sigma1));
	int n = isfinite(b) ? (int)lround(b) : 2;
	return n < 2 ? 2 : n > 13 ? 13 : n;
}

double plan_sigma(int i, double sigma1)
{
	return sigma1 * pow(2.0, (i - 1) / 2.0);
}

void plan_weights(int b, double sigma1, double power, double contrast,
                  double *k_out)
{
	double lg[XS_MAX_SCALES + 1], top = -INFINITY, sum = 0;
	for (int i = 0; i <= b; i++) {
		lg[i] = power * log(plan_sigma(i, sigma1));
		top = fmax(top, lg[i]);
	}
	for (int i = 0; i <= b; i++)
		sum += exp(lg[i] - top);
	for (int i = 0; i <= b; i++)
		k_out[i] = contrast * exp(lg[i] - top) / sum;
}
