# botlab parameters. Every value here is the compiled-in default (tests/config checks that they
# agree); copy this file, change what you need and pass it with --config FILE. Flags override it:
# --<key>, dotted for nested sections (e.g. --action.k1 0.03). Print the effective values of any
# program with --dump-config. Unknown keys and wrong types are errors that name the key.
