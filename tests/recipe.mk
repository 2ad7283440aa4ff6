# The man page's GNU parallel tile recipe, run as written (skips without
# parallel or the shared DEMs).
RECIPE_TESTS = tests/cli_recipe.sh
TESTS += $(RECIPE_TESTS)
EXTRA_DIST += $(RECIPE_TESTS) tests/recipe.mk
