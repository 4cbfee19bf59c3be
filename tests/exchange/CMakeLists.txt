overtake_test(exchange
  SOURCES
    test_exchange.cpp
  LIBRARIES overtake_exchange overtake_io overtake_vehicle_io)
