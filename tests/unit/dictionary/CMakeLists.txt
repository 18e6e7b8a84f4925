numels_add_unit_test(NAME dictionaryTests SOURCES DictTest.cpp OverrideTest.cpp SuggestTest.cpp CaseJsonFuzzTest.cpp)
