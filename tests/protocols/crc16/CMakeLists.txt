protocols_test(crc16_test)
