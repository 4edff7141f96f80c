# Each module registers its unit tests in tests/unit/<module>.cmake.
covis_include_module_files()
