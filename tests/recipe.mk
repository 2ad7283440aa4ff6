# The man page's GNU parallel recipes, run as written: tiles of a raster
# (skips without parallel or the shared DEMs), and jobs on a second
# machine over ssh (skips unless root, without sshd, rsync or parallel).
RECIPE_TESTS = tests/cli_recipe.sh tests/cli_parallel_ssh.sh
TESTS += $(RECIPE_TESTS)
EXTRA_DIST += $(RECIPE_TESTS) tests/recipe.mk
