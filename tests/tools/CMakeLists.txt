# Unit tests of the Python tools in tutorials/tools and bench (Debian's python3 with
# numpy and matplotlib, named by each test's first line as by the tools').
function(add_tool_test name script)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(${name} PROPERTIES LABELS "unit" TIMEOUT 60)
endfunction()

add_tool_test(tools.ensembleStats testEnsembleStats.py)
add_tool_test(tools.sweepSummary testSweepSummary.py)
add_tool_test(tools.loadingSummary testLoadingSummary.py)
add_tool_test(tools.stiffnessSummary testStiffnessSummary.py)
add_tool_test(tools.tradeTable testTradeTable.py)
add_tool_test(tools.tradeStudyTable testTradeStudyTable.py)
