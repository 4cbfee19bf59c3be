overtake_test(exchange
  SOURCES
    test_exchange.cpp
  LIBRARIES overtake_exchange)
