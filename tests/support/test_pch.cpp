// The translation unit that builds the tests' precompiled header (cmake/BotlabTesting.cmake:
// GoogleTest is parsed once per build instead of once per test file, 2-3 s each).
