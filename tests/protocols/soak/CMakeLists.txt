protocols_test(soak_test)
