# Campaign 'real-line-headway': run `gnuplot plots.gp` in this folder.

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "energy.png"
reset
set multiplot title "Energy J1 + J2 against follower.depart [s]: real-line-headway"
set xlabel "follower.depart [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.9032258064516129
unset title
plot "energy.dat" index 1 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
set origin 0,0.9032258064516129
set size 1,0.05161290322580645
unset title
unset xlabel
unset ylabel
unset tics
unset border
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
set key center center horizontal maxcols 3 samplen 3
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
unset multiplot
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "energy.svg"
reset
set multiplot title "Energy J1 + J2 against follower.depart [s]: real-line-headway"
set xlabel "follower.depart [s]"
set ylabel "J1 + J2 [J/kg]"
set grid
unset key
set origin 0,0
set size 1,0.9032258064516129
unset title
plot "energy.dat" index 1 using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", "energy.dat" index 0 using 1:2 with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
set origin 0,0.9032258064516129
set size 1,0.05161290322580645
unset title
unset xlabel
unset ylabel
unset tics
unset border
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
set key center center horizontal maxcols 3 samplen 3
plot NaN with lines dashtype 2 linewidth 2 linecolor rgb "black" title "both trains alone (lower bound)", NaN with linespoints linewidth 1.5 linecolor rgb "#1f77b4" dashtype 1 pointtype 6 pointsize 1.8 title "cobyla"
unset multiplot
unset output

set terminal pngcairo size 1000,620 noenhanced font "sans,10"
set output "convergence.png"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: real-line-headway"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 1 title "cobyla"
unset output
set terminal svg size 1000,620 noenhanced font "sans,10" background "white"
set output "convergence.svg"
reset
set title "Convergence: best J1 + J2 so far minus the best final J at the same point: real-line-headway"
set xlabel "evaluations"
set ylabel "excess energy [J/kg]"
set logscale y
set format y "%.0e"
set grid
set key top right
plot "convergence-cobyla.dat" using 1:2 with steps linewidth 1 linecolor 1 title "cobyla"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 108, cobyla, J1 + J2 = 7404.375 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 108, cobyla, J1 + J2 = 7404.375 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 108, cobyla, J1 + J2 = 7404.375 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8006651455990026 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8006651455990026 to 6,3.750043631469665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.750043631469665 to 8,4.699422117340327 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.699422117340327 to 10,5.648800603210988 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.648800603210988 to 12,6.5981790890816505 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.5981790890816505 to 14,7.547557574952312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.547557574952312 to 16,8.496936060822973 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.496936060822973 to 18,9.446314546693635 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.446314546693635 to 20,10.3956930325643 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.3956930325643 to 22,11.345071518434962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.345071518434962 to 24,12.294450004305624 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.294450004305624 to 30,15.151883415541665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.151883415541665 to 32,16.214347028388875 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.214347028388875 to 34,17.28853265190964 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.28853265190964 to 36,18.362718275430407 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.362718275430407 to 38,19.436903898951176 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.436903898951176 to 40,20.51341452280104 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.51341452280104 to 42,21.671854391735913 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.671854391735913 to 44,22.97030941084724 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.97030941084724 to 46,24.443476944989097 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.443476944989097 to 48,26.144078320514307 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.144078320514307 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8 to 2,3.09682750858123 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.09682750858123 to 4,4.192842543451727 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.192842543451727 to 6,5.288857578322223 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.288857578322223 to 8,6.38487261319272 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.38487261319272 to 10,7.4808876480632165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.4808876480632165 to 12,8.576902682933712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.576902682933712 to 14,9.672917717804209 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.672917717804209 to 16,10.768932752674706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.768932752674706 to 18,11.864947787545201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.864947787545201 to 20,12.960962822415699 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.960962822415699 to 22,14.056977857286196 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.056977857286196 to 24,15.151883415541668 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.151883415541668 to 30,18.153020352909223 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.153020352909223 to 32,19.15306660901639 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.15306660901639 to 34,20.153112865123553 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.153112865123553 to 36,21.15315912123072 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.15315912123072 to 38,22.153205377337883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.153205377337883 to 40,23.15325163344505 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.15325163344505 to 42,24.153297889552213 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.153297889552213 to 44,25.20607305770973 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.20607305770973 to 46,26.442190979160248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.442190979160248 to 48,27.931820092864687 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.931820092864687 to 48.531,28.525738826862387 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 108, cobyla, J1 + J2 = 7404.375 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8006651455990026 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8006651455990026 to 6,3.750043631469665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.750043631469665 to 8,4.699422117340327 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.699422117340327 to 10,5.648800603210988 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.648800603210988 to 12,6.5981790890816505 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.5981790890816505 to 14,7.547557574952312 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.547557574952312 to 16,8.496936060822973 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.496936060822973 to 18,9.446314546693635 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.446314546693635 to 20,10.3956930325643 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.3956930325643 to 22,11.345071518434962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.345071518434962 to 24,12.294450004305624 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.294450004305624 to 30,15.151883415541665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.151883415541665 to 32,16.214347028388875 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.214347028388875 to 34,17.28853265190964 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.28853265190964 to 36,18.362718275430407 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.362718275430407 to 38,19.436903898951176 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.436903898951176 to 40,20.51341452280104 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.51341452280104 to 42,21.671854391735913 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.671854391735913 to 44,22.97030941084724 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.97030941084724 to 46,24.443476944989097 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.443476944989097 to 48,26.144078320514307 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.144078320514307 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8 to 2,3.09682750858123 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.09682750858123 to 4,4.192842543451727 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.192842543451727 to 6,5.288857578322223 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.288857578322223 to 8,6.38487261319272 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.38487261319272 to 10,7.4808876480632165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.4808876480632165 to 12,8.576902682933712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.576902682933712 to 14,9.672917717804209 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.672917717804209 to 16,10.768932752674706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.768932752674706 to 18,11.864947787545201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.864947787545201 to 20,12.960962822415699 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.960962822415699 to 22,14.056977857286196 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.056977857286196 to 24,15.151883415541668 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.151883415541668 to 30,18.153020352909223 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.153020352909223 to 32,19.15306660901639 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.15306660901639 to 34,20.153112865123553 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.153112865123553 to 36,21.15315912123072 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.15315912123072 to 38,22.153205377337883 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.153205377337883 to 40,23.15325163344505 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.15325163344505 to 42,24.153297889552213 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.153297889552213 to 44,25.20607305770973 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.20607305770973 to 46,26.442190979160248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.442190979160248 to 48,27.931820092864687 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.931820092864687 to 48.531,28.525738826862387 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-22b0de16f8255a07-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 110, cobyla, J1 + J2 = 7402.626 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 110, cobyla, J1 + J2 = 7402.626 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 110, cobyla, J1 + J2 = 7402.626 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8008944507535802 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8008944507535802 to 6,3.751687736563783 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.751687736563783 to 8,4.702481022373986 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.702481022373986 to 10,5.653274308184189 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.653274308184189 to 12,6.604067593994391 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.604067593994391 to 14,7.554860879804594 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.554860879804594 to 16,8.505654165614796 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.505654165614796 to 18,9.456447451425 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.456447451425 to 20,10.407240737235204 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.407240737235204 to 22,11.358034023045407 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.358034023045407 to 24,12.30882730885561 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.30882730885561 to 30,15.170052665022201 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.170052665022201 to 32,16.231285514009137 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.231285514009137 to 34,17.303602681448464 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.303602681448464 to 36,18.375919848887794 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.375919848887794 to 38,19.44823701632712 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.44823701632712 to 40,20.52298176276794 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.52298176276794 to 42,21.6798888456176 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.6798888456176 to 44,22.97646404507094 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.97646404507094 to 46,24.447244451080646 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.447244451080646 to 48,26.144658863505793 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.144658863505793 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8333333333333333 to 2,3.1292131270575894 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.1292131270575894 to 4,4.223930461282157 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.223930461282157 to 6,5.318647795506725 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.318647795506725 to 8,6.413365129731293 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.413365129731293 to 10,7.508082463955861 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.508082463955861 to 12,8.60279979818043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.60279979818043 to 14,9.697517132404998 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.697517132404998 to 16,10.792234466629566 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.792234466629566 to 18,11.886951800854133 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.886951800854133 to 20,12.981669135078702 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.981669135078702 to 22,14.07638646930327 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.07638646930327 to 24,15.170052665022201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.170052665022201 to 30,18.174711462342927 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.174711462342927 to 32,19.175948302685686 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.175948302685686 to 34,20.177185143028446 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.177185143028446 to 36,21.178421983371205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.178421983371205 to 38,22.179658823713964 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.179658823713964 to 40,23.180895664056724 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.180895664056724 to 42,24.182132504399483 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.182132504399483 to 44,25.235930444969565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.235930444969565 to 46,26.473318689959193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.473318689959193 to 48,27.964739076708515 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.964739076708515 to 48.531,28.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 110, cobyla, J1 + J2 = 7402.626 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8008944507535802 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8008944507535802 to 6,3.751687736563783 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.751687736563783 to 8,4.702481022373986 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.702481022373986 to 10,5.653274308184189 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.653274308184189 to 12,6.604067593994391 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.604067593994391 to 14,7.554860879804594 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.554860879804594 to 16,8.505654165614796 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.505654165614796 to 18,9.456447451425 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.456447451425 to 20,10.407240737235204 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.407240737235204 to 22,11.358034023045407 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.358034023045407 to 24,12.30882730885561 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.30882730885561 to 30,15.170052665022201 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.170052665022201 to 32,16.231285514009137 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.231285514009137 to 34,17.303602681448464 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.303602681448464 to 36,18.375919848887794 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.375919848887794 to 38,19.44823701632712 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.44823701632712 to 40,20.52298176276794 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.52298176276794 to 42,21.6798888456176 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.6798888456176 to 44,22.97646404507094 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.97646404507094 to 46,24.447244451080646 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.447244451080646 to 48,26.144658863505793 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.144658863505793 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.8333333333333333 to 2,3.1292131270575894 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.1292131270575894 to 4,4.223930461282157 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.223930461282157 to 6,5.318647795506725 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.318647795506725 to 8,6.413365129731293 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.413365129731293 to 10,7.508082463955861 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.508082463955861 to 12,8.60279979818043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.60279979818043 to 14,9.697517132404998 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.697517132404998 to 16,10.792234466629566 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.792234466629566 to 18,11.886951800854133 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.886951800854133 to 20,12.981669135078702 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,12.981669135078702 to 22,14.07638646930327 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.07638646930327 to 24,15.170052665022201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.170052665022201 to 30,18.174711462342927 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.174711462342927 to 32,19.175948302685686 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.175948302685686 to 34,20.177185143028446 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.177185143028446 to 36,21.178421983371205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.178421983371205 to 38,22.179658823713964 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.179658823713964 to 40,23.180895664056724 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.180895664056724 to 42,24.182132504399483 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.182132504399483 to 44,25.235930444969565 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.235930444969565 to 46,26.473318689959193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.473318689959193 to 48,27.964739076708515 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,27.964739076708515 to 48.531,28.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-51674dd999d37445-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 115, cobyla, J1 + J2 = 7398.453 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 115, cobyla, J1 + J2 = 7398.453 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 115, cobyla, J1 + J2 = 7398.453 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.80152937542664 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.80152937542664 to 6,3.755853224041053 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.755853224041053 to 8,4.710177072655466 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.710177072655466 to 10,5.6645009212698785 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.6645009212698785 to 12,6.618824769884291 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.618824769884291 to 14,7.573148618498704 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.573148618498704 to 16,8.527472467113116 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.527472467113116 to 18,9.481796315727529 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.481796315727529 to 20,10.43612016434194 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.43612016434194 to 22,11.390444012956353 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.390444012956353 to 24,12.344767861570766 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.344767861570766 to 30,15.215498411999409 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.215498411999409 to 32,16.273573801793425 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.273573801793425 to 34,17.341226185470664 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.341226185470664 to 36,18.408878569147898 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.408878569147898 to 38,19.47653095282514 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.47653095282514 to 40,20.546875841171133 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.546875841171133 to 42,21.69994709922948 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.69994709922948 to 44,22.991820955288976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.991820955288976 to 46,24.456636463369726 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.456636463369726 to 48,26.14609763095989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.14609763095989 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.9166666666666667 to 2,3.2101842449013898 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2101842449013898 to 4,4.301659410417288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.301659410417288 to 6,5.3931345759331855 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.3931345759331855 to 8,6.484609741449082 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.484609741449082 to 10,7.57608490696498 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.57608490696498 to 12,8.667560072480878 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.667560072480878 to 14,9.759035237996777 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.759035237996777 to 16,10.850510403512676 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.850510403512676 to 18,11.941985569028573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.941985569028573 to 20,13.033460734544471 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.033460734544471 to 22,14.12493590006037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.12493590006037 to 24,15.215498411999414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.215498411999414 to 30,18.228960643198846 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.228960643198846 to 32,19.233171722088738 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.233171722088738 to 34,20.23738280097863 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.23738280097863 to 36,21.241593879868518 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.241593879868518 to 38,22.24580495875841 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.24580495875841 to 40,23.2500160376483 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.2500160376483 to 42,24.25422711653819 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.25422711653819 to 44,25.310580067763443 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.310580067763443 to 46,26.55113901164406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.55113901164406 to 48,28.04703419332365 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.04703419332365 to 48.531,28.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 115, cobyla, J1 + J2 = 7398.453 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.80152937542664 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.80152937542664 to 6,3.755853224041053 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.755853224041053 to 8,4.710177072655466 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.710177072655466 to 10,5.6645009212698785 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.6645009212698785 to 12,6.618824769884291 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.618824769884291 to 14,7.573148618498704 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.573148618498704 to 16,8.527472467113116 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.527472467113116 to 18,9.481796315727529 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.481796315727529 to 20,10.43612016434194 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.43612016434194 to 22,11.390444012956353 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.390444012956353 to 24,12.344767861570766 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.344767861570766 to 30,15.215498411999409 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.215498411999409 to 32,16.273573801793425 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.273573801793425 to 34,17.341226185470664 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.341226185470664 to 36,18.408878569147898 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.408878569147898 to 38,19.47653095282514 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.47653095282514 to 40,20.546875841171133 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.546875841171133 to 42,21.69994709922948 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.69994709922948 to 44,22.991820955288976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,22.991820955288976 to 46,24.456636463369726 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.456636463369726 to 48,26.14609763095989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.14609763095989 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,1.9166666666666667 to 2,3.2101842449013898 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2101842449013898 to 4,4.301659410417288 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.301659410417288 to 6,5.3931345759331855 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.3931345759331855 to 8,6.484609741449082 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.484609741449082 to 10,7.57608490696498 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.57608490696498 to 12,8.667560072480878 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.667560072480878 to 14,9.759035237996777 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.759035237996777 to 16,10.850510403512676 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.850510403512676 to 18,11.941985569028573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.941985569028573 to 20,13.033460734544471 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.033460734544471 to 22,14.12493590006037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.12493590006037 to 24,15.215498411999414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.215498411999414 to 30,18.228960643198846 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.228960643198846 to 32,19.233171722088738 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.233171722088738 to 34,20.23738280097863 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.23738280097863 to 36,21.241593879868518 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.241593879868518 to 38,22.24580495875841 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.24580495875841 to 40,23.2500160376483 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.2500160376483 to 42,24.25422711653819 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.25422711653819 to 44,25.310580067763443 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.310580067763443 to 46,26.55113901164406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.55113901164406 to 48,28.04703419332365 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.04703419332365 to 48.531,28.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-facfa51099b6e1db-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 120, cobyla, J1 + J2 = 7394.569 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 120, cobyla, J1 + J2 = 7394.569 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 120, cobyla, J1 + J2 = 7394.569 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8022503551228852 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8022503551228852 to 6,3.760095492978348 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.760095492978348 to 8,4.7179406308338105 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.7179406308338105 to 10,5.6757857686892725 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.6757857686892725 to 12,6.633630906544735 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.633630906544735 to 14,7.591476044400197 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.591476044400197 to 16,8.54932118225566 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.54932118225566 to 18,9.507166320111123 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.507166320111123 to 20,10.465011457966588 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.465011457966588 to 22,11.42285659582205 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.42285659582205 to 24,12.380701733677514 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.380701733677514 to 30,15.260974507273563 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.260974507273563 to 32,16.31577971491962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.31577971491962 to 34,17.378776336910946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.378776336910946 to 36,18.441772958902273 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.441772958902273 to 38,19.504769580893598 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.504769580893598 to 40,20.570735543423382 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.570735543423382 to 42,21.719965501312945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.719965501312945 to 44,23.007135496893923 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.007135496893923 to 46,24.465990317485844 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.465990317485844 to 48,26.147518413903597 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.147518413903597 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2 to 2,3.2911653949184783 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2911653949184783 to 4,4.379401182335442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.379401182335442 to 6,5.467636969752406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.467636969752406 to 8,6.55587275716937 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.55587275716937 to 10,7.6441085445863335 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.6441085445863335 to 12,8.732344332003297 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.732344332003297 to 14,9.820580119420262 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.820580119420262 to 16,10.908815906837225 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.908815906837225 to 18,11.99705169425419 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.99705169425419 to 20,13.085287481671152 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.085287481671152 to 22,14.173523269088117 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.173523269088117 to 24,15.260974507273556 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.260974507273556 to 30,18.283238921421102 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.283238921421102 to 32,19.29042121929275 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.29042121929275 to 34,20.2976035171644 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.2976035171644 to 36,21.304785815036045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.304785815036045 to 38,22.311968112907696 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.311968112907696 to 40,23.319150410779343 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.319150410779343 to 42,24.32633270865099 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.32633270865099 to 44,25.3852380780602 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.3852380780602 to 46,26.62896058320961 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.62896058320961 to 48,28.129325938399358 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.129325938399358 to 48.531,28.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 120, cobyla, J1 + J2 = 7394.569 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8022503551228852 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8022503551228852 to 6,3.760095492978348 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.760095492978348 to 8,4.7179406308338105 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.7179406308338105 to 10,5.6757857686892725 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.6757857686892725 to 12,6.633630906544735 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.633630906544735 to 14,7.591476044400197 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.591476044400197 to 16,8.54932118225566 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.54932118225566 to 18,9.507166320111123 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.507166320111123 to 20,10.465011457966588 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.465011457966588 to 22,11.42285659582205 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.42285659582205 to 24,12.380701733677514 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.380701733677514 to 30,15.260974507273563 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.260974507273563 to 32,16.31577971491962 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.31577971491962 to 34,17.378776336910946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.378776336910946 to 36,18.441772958902273 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.441772958902273 to 38,19.504769580893598 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.504769580893598 to 40,20.570735543423382 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.570735543423382 to 42,21.719965501312945 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.719965501312945 to 44,23.007135496893923 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.007135496893923 to 46,24.465990317485844 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.465990317485844 to 48,26.147518413903597 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.147518413903597 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2 to 2,3.2911653949184783 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.2911653949184783 to 4,4.379401182335442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.379401182335442 to 6,5.467636969752406 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.467636969752406 to 8,6.55587275716937 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.55587275716937 to 10,7.6441085445863335 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.6441085445863335 to 12,8.732344332003297 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.732344332003297 to 14,9.820580119420262 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.820580119420262 to 16,10.908815906837225 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,10.908815906837225 to 18,11.99705169425419 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,11.99705169425419 to 20,13.085287481671152 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.085287481671152 to 22,14.173523269088117 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.173523269088117 to 24,15.260974507273556 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.260974507273556 to 30,18.283238921421102 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.283238921421102 to 32,19.29042121929275 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.29042121929275 to 34,20.2976035171644 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.2976035171644 to 36,21.304785815036045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.304785815036045 to 38,22.311968112907696 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.311968112907696 to 40,23.319150410779343 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.319150410779343 to 42,24.32633270865099 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.32633270865099 to 44,25.3852380780602 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.3852380780602 to 46,26.62896058320961 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.62896058320961 to 48,28.129325938399358 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.129325938399358 to 48.531,28.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-392b110941208b8f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 130, cobyla, J1 + J2 = 7387.662 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 130, cobyla, J1 + J2 = 7387.662 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 130, cobyla, J1 + J2 = 7387.662 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8039404610175462 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8039404610175462 to 6,3.7687993384777445 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7687993384777445 to 8,4.733658215937942 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.733658215937942 to 10,5.698517093398141 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.698517093398141 to 12,6.663375970858339 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.663375970858339 to 14,7.628234848318537 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.628234848318537 to 16,8.593093725778736 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.593093725778736 to 18,9.557952603238935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.557952603238935 to 20,10.522811480699135 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.522811480699135 to 22,11.487670358159333 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.487670358159333 to 24,12.452529235619531 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.452529235619531 to 30,15.352000085521729 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.352000085521729 to 32,16.399938833587704 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.399938833587704 to 34,17.453651529244894 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.453651529244894 to 36,18.507364224902084 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.507364224902084 to 38,19.561076920559277 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.561076920559277 to 40,20.618347305602978 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.618347305602978 to 42,21.75987911135425 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.75987911135425 to 44,23.0376348984422 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.0376348984422 to 46,24.484582204512158 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.484582204512158 to 48,26.15030578044603 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15030578044603 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.1666666666666665 to 2,3.453156976328567 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.453156976328567 to 4,4.53492078837933 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.53492078837933 to 6,5.616684600430094 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.616684600430094 to 8,6.698448412480858 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.698448412480858 to 10,7.780212224531622 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.780212224531622 to 12,8.861976036582385 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.861976036582385 to 14,9.94373984863315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.94373984863315 to 16,11.025503660683913 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.025503660683913 to 18,12.107267472734678 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.107267472734678 to 20,13.189031284785441 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.189031284785441 to 22,14.270795096836205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.270795096836205 to 24,15.352000085521732 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.352000085521732 to 30,18.391869377003108 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.391869377003108 to 32,19.40498643827902 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.40498643827902 to 34,20.418103499554935 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.418103499554935 to 36,21.431220560830848 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.431220560830848 to 38,22.44433762210676 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.44433762210676 to 40,23.45745468338267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.45745468338267 to 42,24.470571744658585 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.470571744658585 to 44,25.534575451695552 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.534575451695552 to 46,26.784605122022718 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.784605122022718 to 48,28.293898968914984 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.293898968914984 to 48.531,28.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 130, cobyla, J1 + J2 = 7387.662 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8039404610175462 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8039404610175462 to 6,3.7687993384777445 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7687993384777445 to 8,4.733658215937942 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.733658215937942 to 10,5.698517093398141 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.698517093398141 to 12,6.663375970858339 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.663375970858339 to 14,7.628234848318537 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.628234848318537 to 16,8.593093725778736 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.593093725778736 to 18,9.557952603238935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.557952603238935 to 20,10.522811480699135 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.522811480699135 to 22,11.487670358159333 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.487670358159333 to 24,12.452529235619531 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.452529235619531 to 30,15.352000085521729 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.352000085521729 to 32,16.399938833587704 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.399938833587704 to 34,17.453651529244894 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.453651529244894 to 36,18.507364224902084 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.507364224902084 to 38,19.561076920559277 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.561076920559277 to 40,20.618347305602978 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.618347305602978 to 42,21.75987911135425 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.75987911135425 to 44,23.0376348984422 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.0376348984422 to 46,24.484582204512158 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.484582204512158 to 48,26.15030578044603 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.15030578044603 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.1666666666666665 to 2,3.453156976328567 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.453156976328567 to 4,4.53492078837933 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.53492078837933 to 6,5.616684600430094 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.616684600430094 to 8,6.698448412480858 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.698448412480858 to 10,7.780212224531622 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.780212224531622 to 12,8.861976036582385 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.861976036582385 to 14,9.94373984863315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,9.94373984863315 to 16,11.025503660683913 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.025503660683913 to 18,12.107267472734678 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.107267472734678 to 20,13.189031284785441 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.189031284785441 to 22,14.270795096836205 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.270795096836205 to 24,15.352000085521732 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.352000085521732 to 30,18.391869377003108 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.391869377003108 to 32,19.40498643827902 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.40498643827902 to 34,20.418103499554935 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.418103499554935 to 36,21.431220560830848 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.431220560830848 to 38,22.44433762210676 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.44433762210676 to 40,23.45745468338267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.45745468338267 to 42,24.470571744658585 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.470571744658585 to 44,25.534575451695552 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.534575451695552 to 46,26.784605122022718 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.784605122022718 to 48,28.293898968914984 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.293898968914984 to 48.531,28.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-b4aed17ee6ed0979-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 140, cobyla, J1 + J2 = 7381.9 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 140, cobyla, J1 + J2 = 7381.9 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 140, cobyla, J1 + J2 = 7381.9 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8059453144223476 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8059453144223476 to 6,3.777777937632893 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.777777937632893 to 8,4.749610560843439 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.749610560843439 to 10,5.721443184053984 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.721443184053984 to 12,6.69327580726453 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.69327580726453 to 14,7.665108430475075 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.665108430475075 to 16,8.636941053685621 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.636941053685621 to 18,9.608773676896165 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.608773676896165 to 20,10.58060630010671 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.58060630010671 to 22,11.552438923317254 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.552438923317254 to 24,12.524271546527798 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.524271546527798 to 30,15.443096706374064 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.443096706374064 to 32,16.48375369031235 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.48375369031235 to 34,17.528219920370294 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.528219920370294 to 36,18.57268615042824 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.57268615042824 to 38,19.617152380486182 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.617152380486182 to 40,20.66580915574408 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.66580915574408 to 42,21.799623363593973 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.799623363593973 to 44,23.067957850961797 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.067957850961797 to 46,24.503017886432758 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.503017886432758 to 48,26.153020545547985 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.153020545547985 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.3333333333333335 to 2,3.615186456900237 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.615186456900237 to 4,4.690484910675793 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.690484910675793 to 6,5.76578336445135 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.76578336445135 to 8,6.841081818226906 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.841081818226906 to 10,7.916380272002461 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.916380272002461 to 12,8.991678725778018 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.991678725778018 to 14,10.066977179553572 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.066977179553572 to 16,11.142275633329128 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.142275633329128 to 18,12.217574087104683 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.217574087104683 to 20,13.29287254088024 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.29287254088024 to 22,14.368170994655795 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.368170994655795 to 24,15.443096706374066 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.443096706374066 to 30,18.500578101386246 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.500578101386246 to 32,19.519621789003914 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.519621789003914 to 34,20.53866547662158 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.53866547662158 to 36,21.55770916423925 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.55770916423925 to 38,22.576752851856913 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.576752851856913 to 40,23.59579653947458 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.59579653947458 to 42,24.614840227092248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.614840227092248 to 44,25.68393555635263 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.68393555635263 to 46,26.940247967400797 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.940247967400797 to 48,28.458457529581544 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.458457529581544 to 48.531,29.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 140, cobyla, J1 + J2 = 7381.9 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8059453144223476 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8059453144223476 to 6,3.777777937632893 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.777777937632893 to 8,4.749610560843439 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.749610560843439 to 10,5.721443184053984 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.721443184053984 to 12,6.69327580726453 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.69327580726453 to 14,7.665108430475075 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.665108430475075 to 16,8.636941053685621 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.636941053685621 to 18,9.608773676896165 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.608773676896165 to 20,10.58060630010671 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.58060630010671 to 22,11.552438923317254 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.552438923317254 to 24,12.524271546527798 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.524271546527798 to 30,15.443096706374064 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.443096706374064 to 32,16.48375369031235 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.48375369031235 to 34,17.528219920370294 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.528219920370294 to 36,18.57268615042824 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.57268615042824 to 38,19.617152380486182 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.617152380486182 to 40,20.66580915574408 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.66580915574408 to 42,21.799623363593973 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.799623363593973 to 44,23.067957850961797 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.067957850961797 to 46,24.503017886432758 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.503017886432758 to 48,26.153020545547985 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.153020545547985 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.3333333333333335 to 2,3.615186456900237 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.615186456900237 to 4,4.690484910675793 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.690484910675793 to 6,5.76578336445135 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.76578336445135 to 8,6.841081818226906 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.841081818226906 to 10,7.916380272002461 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,7.916380272002461 to 12,8.991678725778018 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,8.991678725778018 to 14,10.066977179553572 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.066977179553572 to 16,11.142275633329128 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.142275633329128 to 18,12.217574087104683 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.217574087104683 to 20,13.29287254088024 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.29287254088024 to 22,14.368170994655795 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.368170994655795 to 24,15.443096706374066 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.443096706374066 to 30,18.500578101386246 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.500578101386246 to 32,19.519621789003914 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.519621789003914 to 34,20.53866547662158 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.53866547662158 to 36,21.55770916423925 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.55770916423925 to 38,22.576752851856913 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.576752851856913 to 40,23.59579653947458 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.59579653947458 to 42,24.614840227092248 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.614840227092248 to 44,25.68393555635263 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.68393555635263 to 46,26.940247967400797 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,26.940247967400797 to 48,28.458457529581544 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.458457529581544 to 48.531,29.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-12d8c8a4d033d187-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 150, cobyla, J1 + J2 = 7377.282 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 150, cobyla, J1 + J2 = 7377.282 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 150, cobyla, J1 + J2 = 7377.282 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8082462891418674 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8082462891418674 to 6,3.7870107421647807 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7870107421647807 to 8,4.765775195187695 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.765775195187695 to 10,5.744539648210608 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.744539648210608 to 12,6.723304101233523 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.723304101233523 to 14,7.702068554256437 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.702068554256437 to 16,8.68083300727935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.68083300727935 to 18,9.659597460302264 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.659597460302264 to 20,10.638361913325179 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.638361913325179 to 22,11.617126366348092 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.617126366348092 to 24,12.595890819371006 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.595890819371006 to 30,15.534232090278412 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.534232090278412 to 32,16.567214793342114 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.567214793342114 to 34,17.602472893472743 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.602472893472743 to 36,18.637730993603373 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.637730993603373 to 38,19.672989093734 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.672989093734 to 40,20.71311304251689 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.71311304251689 to 42,21.839191837923416 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.839191837923416 to 44,23.09809989389878 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.09809989389878 to 46,24.521295112003752 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.521295112003752 to 48,26.155662292813485 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.155662292813485 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.5 to 2,3.777252534368599 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.777252534368599 to 4,4.846089332689409 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.846089332689409 to 6,5.914926131010219 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.914926131010219 to 8,6.9837629293310295 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.9837629293310295 to 10,8.05259972765184 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.05259972765184 to 12,9.12143652597265 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.12143652597265 to 14,10.190273324293459 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.190273324293459 to 16,11.259110122614269 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.259110122614269 to 18,12.32794692093508 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.32794692093508 to 20,13.39678371925589 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.39678371925589 to 22,14.4656205175767 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.4656205175767 to 24,15.534232090278412 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.534232090278412 to 30,18.609340760086994 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.609340760086994 to 32,19.634305452766895 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.634305452766895 to 34,20.659270145446794 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.659270145446794 to 36,21.6842348381267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.6842348381267 to 38,22.709199530806597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.709199530806597 to 40,23.7341642234865 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.7341642234865 to 42,24.759128916166397 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.759128916166397 to 44,25.83331149291649 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.83331149291649 to 46,27.095884822111255 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.095884822111255 to 48,28.623000961291357 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.623000961291357 to 48.531,29.225738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 150, cobyla, J1 + J2 = 7377.282 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8082462891418674 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8082462891418674 to 6,3.7870107421647807 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7870107421647807 to 8,4.765775195187695 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.765775195187695 to 10,5.744539648210608 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.744539648210608 to 12,6.723304101233523 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.723304101233523 to 14,7.702068554256437 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.702068554256437 to 16,8.68083300727935 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.68083300727935 to 18,9.659597460302264 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.659597460302264 to 20,10.638361913325179 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.638361913325179 to 22,11.617126366348092 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.617126366348092 to 24,12.595890819371006 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.595890819371006 to 30,15.534232090278412 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.534232090278412 to 32,16.567214793342114 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.567214793342114 to 34,17.602472893472743 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.602472893472743 to 36,18.637730993603373 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.637730993603373 to 38,19.672989093734 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.672989093734 to 40,20.71311304251689 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.71311304251689 to 42,21.839191837923416 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.839191837923416 to 44,23.09809989389878 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.09809989389878 to 46,24.521295112003752 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.521295112003752 to 48,26.155662292813485 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.155662292813485 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.5 to 2,3.777252534368599 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.777252534368599 to 4,4.846089332689409 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,4.846089332689409 to 6,5.914926131010219 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,5.914926131010219 to 8,6.9837629293310295 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,6.9837629293310295 to 10,8.05259972765184 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.05259972765184 to 12,9.12143652597265 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.12143652597265 to 14,10.190273324293459 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.190273324293459 to 16,11.259110122614269 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.259110122614269 to 18,12.32794692093508 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.32794692093508 to 20,13.39678371925589 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.39678371925589 to 22,14.4656205175767 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.4656205175767 to 24,15.534232090278412 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.534232090278412 to 30,18.609340760086994 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.609340760086994 to 32,19.634305452766895 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.634305452766895 to 34,20.659270145446794 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.659270145446794 to 36,21.6842348381267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.6842348381267 to 38,22.709199530806597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.709199530806597 to 40,23.7341642234865 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.7341642234865 to 42,24.759128916166397 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.759128916166397 to 44,25.83331149291649 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.83331149291649 to 46,27.095884822111255 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.095884822111255 to 48,28.623000961291357 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.623000961291357 to 48.531,29.225738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-d9edefb01391207d-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 160, cobyla, J1 + J2 = 7373.804 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 160, cobyla, J1 + J2 = 7373.804 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 160, cobyla, J1 + J2 = 7373.804 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.810825535690854 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.810825535690854 to 6,3.7964779770573513 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7964779770573513 to 8,4.782130418423849 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.782130418423849 to 10,5.767782859790346 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.767782859790346 to 12,6.753435301156844 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.753435301156844 to 14,7.739087742523342 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.739087742523342 to 16,8.72474018388984 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.72474018388984 to 18,9.710392625256338 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.710392625256338 to 20,10.696045066622837 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.696045066622837 to 22,11.681697507989334 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.681697507989334 to 24,12.667349949355833 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.667349949355833 to 30,15.625374785363372 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.625374785363372 to 32,16.650312742548 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.650312742548 to 34,17.676401912287993 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.676401912287993 to 36,18.702491082027983 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.702491082027983 to 38,19.72858025176798 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.72858025176798 to 40,20.760250987636912 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.760250987636912 to 42,21.878578199448977 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.878578199448977 to 44,23.12805665203114 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.12805665203114 to 46,24.53941169372558 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.53941169372558 to 48,26.1582306207004 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.1582306207004 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.6666666666666665 to 2,3.939354046530915 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.939354046530915 to 4,5.001730052446669 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.001730052446669 to 6,6.064106058362421 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.064106058362421 to 8,7.126482064278174 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.126482064278174 to 10,8.188858070193927 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.188858070193927 to 12,9.25123407610968 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.25123407610968 to 14,10.313610082025434 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.313610082025434 to 16,11.375986087941188 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.375986087941188 to 18,12.438362093856941 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.438362093856941 to 20,13.500738099772695 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.500738099772695 to 22,14.563114105688449 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.563114105688449 to 24,15.625374785363375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.625374785363375 to 30,18.718133731027276 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.718133731027276 to 32,19.74901624949853 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.74901624949853 to 34,20.779898767969783 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.779898767969783 to 36,21.81078128644104 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.81078128644104 to 38,22.84166380491229 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.84166380491229 to 40,23.872546323383542 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.872546323383542 to 42,24.903428841854797 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.903428841854797 to 44,25.982696569652784 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.982696569652784 to 46,27.25151149354029 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.25151149354029 to 48,28.787528597885476 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.787528597885476 to 48.531,29.392405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 160, cobyla, J1 + J2 = 7373.804 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.810825535690854 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.810825535690854 to 6,3.7964779770573513 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.7964779770573513 to 8,4.782130418423849 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.782130418423849 to 10,5.767782859790346 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.767782859790346 to 12,6.753435301156844 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.753435301156844 to 14,7.739087742523342 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.739087742523342 to 16,8.72474018388984 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.72474018388984 to 18,9.710392625256338 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.710392625256338 to 20,10.696045066622837 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.696045066622837 to 22,11.681697507989334 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.681697507989334 to 24,12.667349949355833 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.667349949355833 to 30,15.625374785363372 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.625374785363372 to 32,16.650312742548 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.650312742548 to 34,17.676401912287993 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.676401912287993 to 36,18.702491082027983 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.702491082027983 to 38,19.72858025176798 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.72858025176798 to 40,20.760250987636912 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.760250987636912 to 42,21.878578199448977 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.878578199448977 to 44,23.12805665203114 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.12805665203114 to 46,24.53941169372558 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.53941169372558 to 48,26.1582306207004 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.1582306207004 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.6666666666666665 to 2,3.939354046530915 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,3.939354046530915 to 4,5.001730052446669 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.001730052446669 to 6,6.064106058362421 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.064106058362421 to 8,7.126482064278174 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.126482064278174 to 10,8.188858070193927 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.188858070193927 to 12,9.25123407610968 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.25123407610968 to 14,10.313610082025434 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.313610082025434 to 16,11.375986087941188 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.375986087941188 to 18,12.438362093856941 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.438362093856941 to 20,13.500738099772695 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.500738099772695 to 22,14.563114105688449 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.563114105688449 to 24,15.625374785363375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.625374785363375 to 30,18.718133731027276 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.718133731027276 to 32,19.74901624949853 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.74901624949853 to 34,20.779898767969783 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.779898767969783 to 36,21.81078128644104 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.81078128644104 to 38,22.84166380491229 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.84166380491229 to 40,23.872546323383542 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,23.872546323383542 to 42,24.903428841854797 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,24.903428841854797 to 44,25.982696569652784 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,25.982696569652784 to 46,27.25151149354029 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.25151149354029 to 48,28.787528597885476 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.787528597885476 to 48.531,29.392405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-d546d4a2a5fde65f-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 170, cobyla, J1 + J2 = 7371.469 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 170, cobyla, J1 + J2 = 7371.469 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 170, cobyla, J1 + J2 = 7371.469 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.813665922070595 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.813665922070595 to 6,3.8061605652163832 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.8061605652163832 to 8,4.798655208362172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.798655208362172 to 10,5.791149851507961 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.791149851507961 to 12,6.783644494653749 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.783644494653749 to 14,7.776139137799538 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.776139137799538 to 16,8.768633780945326 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.768633780945326 to 18,9.761128424091114 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.761128424091114 to 20,10.753623067236902 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.753623067236902 to 22,11.74611771038269 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.74611771038269 to 24,12.738612353528477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.738612353528477 to 30,15.716493891544806 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.716493891544806 to 32,16.733037996534016 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.733037996534016 to 34,17.749998314055503 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.749998314055503 to 36,18.766958631576983 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.766958631576983 to 38,19.783918949098467 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.783918949098467 to 40,20.807214956289897 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.807214956289897 to 42,21.917776089765074 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.917776089765074 to 44,23.15782375215081 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.15782375215081 to 46,24.557365456902403 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.557365456902403 to 48,26.16072513546532 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.16072513546532 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.8333333333333335 to 2,4.1014899571496715 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.1014899571496715 to 4,5.157403243903156 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.157403243903156 to 6,6.213316530656639 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.213316530656639 to 8,7.269229817410123 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.269229817410123 to 10,8.325143104163606 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.325143104163606 to 12,9.38105639091709 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.38105639091709 to 14,10.436969677670573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.436969677670573 to 16,11.492882964424059 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.492882964424059 to 18,12.548796251177542 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.548796251177542 to 20,13.604709537931026 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.604709537931026 to 22,14.66062282468451 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.66062282468451 to 24,15.716493891544802 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.716493891544802 to 30,18.826933895118657 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.826933895118657 to 32,19.86373344989249 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.86373344989249 to 34,20.900533004666322 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.900533004666322 to 36,21.937332559440154 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.937332559440154 to 38,22.974132114213987 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.974132114213987 to 40,24.01093166898782 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.01093166898782 to 42,25.04773122376165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.04773122376165 to 44,26.132084241247345 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.132084241247345 to 46,27.40712385592058 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.40712385592058 to 48,28.95203976023175 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.95203976023175 to 48.531,29.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 170, cobyla, J1 + J2 = 7371.469 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.813665922070595 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.813665922070595 to 6,3.8061605652163832 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.8061605652163832 to 8,4.798655208362172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.798655208362172 to 10,5.791149851507961 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.791149851507961 to 12,6.783644494653749 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.783644494653749 to 14,7.776139137799538 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.776139137799538 to 16,8.768633780945326 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.768633780945326 to 18,9.761128424091114 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.761128424091114 to 20,10.753623067236902 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.753623067236902 to 22,11.74611771038269 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.74611771038269 to 24,12.738612353528477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.738612353528477 to 30,15.716493891544806 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.716493891544806 to 32,16.733037996534016 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.733037996534016 to 34,17.749998314055503 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.749998314055503 to 36,18.766958631576983 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.766958631576983 to 38,19.783918949098467 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.783918949098467 to 40,20.807214956289897 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.807214956289897 to 42,21.917776089765074 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.917776089765074 to 44,23.15782375215081 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.15782375215081 to 46,24.557365456902403 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.557365456902403 to 48,26.16072513546532 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.16072513546532 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.8333333333333335 to 2,4.1014899571496715 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.1014899571496715 to 4,5.157403243903156 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.157403243903156 to 6,6.213316530656639 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.213316530656639 to 8,7.269229817410123 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.269229817410123 to 10,8.325143104163606 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.325143104163606 to 12,9.38105639091709 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.38105639091709 to 14,10.436969677670573 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.436969677670573 to 16,11.492882964424059 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.492882964424059 to 18,12.548796251177542 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.548796251177542 to 20,13.604709537931026 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.604709537931026 to 22,14.66062282468451 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.66062282468451 to 24,15.716493891544802 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.716493891544802 to 30,18.826933895118657 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.826933895118657 to 32,19.86373344989249 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.86373344989249 to 34,20.900533004666322 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.900533004666322 to 36,21.937332559440154 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,21.937332559440154 to 38,22.974132114213987 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,22.974132114213987 to 40,24.01093166898782 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.01093166898782 to 42,25.04773122376165 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.04773122376165 to 44,26.132084241247345 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.132084241247345 to 46,27.40712385592058 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.40712385592058 to 48,28.95203976023175 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,28.95203976023175 to 48.531,29.559072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-c6c71cde8cb58519-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 175, cobyla, J1 + J2 = 7370.729 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 175, cobyla, J1 + J2 = 7370.729 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 175, cobyla, J1 + J2 = 7370.729 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.815178882503089 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.815178882503089 to 6,3.8110768652812714 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.8110768652812714 to 8,4.806974848059454 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.806974848059454 to 10,5.802872830837638 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.802872830837638 to 12,6.79877081361582 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.79877081361582 to 14,7.794668796394004 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.794668796394004 to 16,8.790566779172186 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.790566779172186 to 18,9.786464761950368 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.786464761950368 to 20,10.782362744728552 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.782362744728552 to 22,11.778260727506735 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.778260727506735 to 24,12.774158710284919 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.774158710284919 to 30,15.762035371020833 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.762035371020833 to 32,16.77425809878144 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.77425809878144 to 34,17.78666926987607 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.78666926987607 to 36,18.799080440970705 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.799080440970705 to 38,19.811491612065332 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.811491612065332 to 40,20.8306293192241 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.8306293192241 to 42,21.93730248660044 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.93730248660044 to 44,23.172634906699663 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.172634906699663 to 46,24.566280660963756 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.566280660963756 to 48,26.16194459974124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.16194459974124 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.9166666666666665 to 2,4.182570539834136 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.182570539834136 to 4,5.235250909850655 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.235250909850655 to 6,6.287931279867176 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.287931279867176 to 8,7.340611649883696 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.340611649883696 to 10,8.393292019900217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.393292019900217 to 12,9.445972389916736 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.445972389916736 to 14,10.498652759933258 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.498652759933258 to 16,11.551333129949777 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.551333129949777 to 18,12.604013499966298 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.604013499966298 to 20,13.656693869982819 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.656693869982819 to 22,14.709374239999338 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.709374239999338 to 24,15.762035371020836 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.762035371020836 to 30,18.881329800633285 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.881329800633285 to 32,19.921088288254964 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.921088288254964 to 34,20.960846775876643 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.960846775876643 to 36,22.000605263498322 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.000605263498322 to 38,23.040363751120005 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.040363751120005 to 40,24.080122238741684 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.080122238741684 to 42,25.119880726363363 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.119880726363363 to 44,26.20677710877462 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.20677710877462 to 46,27.484923441445574 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.484923441445574 to 48,29.034288956163596 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.034288956163596 to 48.531,29.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 175, cobyla, J1 + J2 = 7370.729 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.815178882503089 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.815178882503089 to 6,3.8110768652812714 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.8110768652812714 to 8,4.806974848059454 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.806974848059454 to 10,5.802872830837638 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.802872830837638 to 12,6.79877081361582 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.79877081361582 to 14,7.794668796394004 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.794668796394004 to 16,8.790566779172186 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.790566779172186 to 18,9.786464761950368 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.786464761950368 to 20,10.782362744728552 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.782362744728552 to 22,11.778260727506735 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.778260727506735 to 24,12.774158710284919 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.774158710284919 to 30,15.762035371020833 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.762035371020833 to 32,16.77425809878144 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.77425809878144 to 34,17.78666926987607 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.78666926987607 to 36,18.799080440970705 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.799080440970705 to 38,19.811491612065332 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.811491612065332 to 40,20.8306293192241 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.8306293192241 to 42,21.93730248660044 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.93730248660044 to 44,23.172634906699663 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.172634906699663 to 46,24.566280660963756 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.566280660963756 to 48,26.16194459974124 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.16194459974124 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,2.9166666666666665 to 2,4.182570539834136 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.182570539834136 to 4,5.235250909850655 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.235250909850655 to 6,6.287931279867176 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.287931279867176 to 8,7.340611649883696 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.340611649883696 to 10,8.393292019900217 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.393292019900217 to 12,9.445972389916736 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.445972389916736 to 14,10.498652759933258 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.498652759933258 to 16,11.551333129949777 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.551333129949777 to 18,12.604013499966298 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.604013499966298 to 20,13.656693869982819 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.656693869982819 to 22,14.709374239999338 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.709374239999338 to 24,15.762035371020836 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.762035371020836 to 30,18.881329800633285 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.881329800633285 to 32,19.921088288254964 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.921088288254964 to 34,20.960846775876643 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,20.960846775876643 to 36,22.000605263498322 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.000605263498322 to 38,23.040363751120005 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.040363751120005 to 40,24.080122238741684 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.080122238741684 to 42,25.119880726363363 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.119880726363363 to 44,26.20677710877462 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.20677710877462 to 46,27.484923441445574 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.484923441445574 to 48,29.034288956163596 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.034288956163596 to 48.531,29.642405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-1d30940f5bc91aa7-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 180, cobyla, J1 + J2 = 7370.275 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 180, cobyla, J1 + J2 = 7370.275 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 180, cobyla, J1 + J2 = 7370.275 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.816750995009666 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.816750995009666 to 6,3.816040114003812 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.816040114003812 to 8,4.815329232997957 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.815329232997957 to 10,5.814618351992103 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.814618351992103 to 12,6.813907470986249 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.813907470986249 to 14,7.813196589980394 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.813196589980394 to 16,8.81248570897454 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.81248570897454 to 18,9.811774827968685 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.811774827968685 to 20,10.81106394696283 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.81106394696283 to 22,11.810353065956976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.810353065956976 to 24,12.809642184951121 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.809642184951121 to 30,15.8075593364194 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.8075593364194 to 32,16.815381142822762 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.815381142822762 to 34,17.82325355004415 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.82325355004415 to 36,18.831125957265535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.831125957265535 to 38,19.838998364486923 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.838998364486923 to 40,20.853997012801457 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.853997012801457 to 42,21.956779256621825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.956779256621825 to 44,23.187396921142874 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.187396921142874 to 46,24.575154298505378 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.575154298505378 to 48,26.163145459793338 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.163145459793338 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3 to 2,4.263659375657193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.263659375657193 to 4,5.3131052993652945 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.3131052993652945 to 6,6.362551223073397 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.362551223073397 to 8,7.411997146781499 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.411997146781499 to 10,8.4614430704896 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.4614430704896 to 12,9.510888994197703 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.510888994197703 to 14,10.560334917905806 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.560334917905806 to 16,11.609780841613908 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.609780841613908 to 18,12.65922676532201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.65922676532201 to 20,13.708672689030113 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.708672689030113 to 22,14.758118612738214 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.758118612738214 to 24,15.807559336419411 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.807559336419411 to 30,18.93571885017911 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.93571885017911 to 32,19.978436967572236 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.978436967572236 to 34,21.02115508496536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.02115508496536 to 36,22.063873202358486 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.063873202358486 to 38,23.10659131975161 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.10659131975161 to 40,24.149309437144737 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.149309437144737 to 42,25.192027554537862 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.192027554537862 to 44,26.281468174167887 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.281468174167887 to 46,27.562717893160862 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.562717893160862 to 48,29.116533765799723 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.116533765799723 to 48.531,29.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 180, cobyla, J1 + J2 = 7370.275 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.816750995009666 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.816750995009666 to 6,3.816040114003812 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.816040114003812 to 8,4.815329232997957 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.815329232997957 to 10,5.814618351992103 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.814618351992103 to 12,6.813907470986249 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.813907470986249 to 14,7.813196589980394 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.813196589980394 to 16,8.81248570897454 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.81248570897454 to 18,9.811774827968685 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.811774827968685 to 20,10.81106394696283 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.81106394696283 to 22,11.810353065956976 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.810353065956976 to 24,12.809642184951121 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.809642184951121 to 30,15.8075593364194 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.8075593364194 to 32,16.815381142822762 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.815381142822762 to 34,17.82325355004415 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.82325355004415 to 36,18.831125957265535 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.831125957265535 to 38,19.838998364486923 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.838998364486923 to 40,20.853997012801457 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.853997012801457 to 42,21.956779256621825 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.956779256621825 to 44,23.187396921142874 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.187396921142874 to 46,24.575154298505378 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.575154298505378 to 48,26.163145459793338 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.163145459793338 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3 to 2,4.263659375657193 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.263659375657193 to 4,5.3131052993652945 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.3131052993652945 to 6,6.362551223073397 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.362551223073397 to 8,7.411997146781499 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.411997146781499 to 10,8.4614430704896 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.4614430704896 to 12,9.510888994197703 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.510888994197703 to 14,10.560334917905806 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.560334917905806 to 16,11.609780841613908 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.609780841613908 to 18,12.65922676532201 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.65922676532201 to 20,13.708672689030113 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.708672689030113 to 22,14.758118612738214 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.758118612738214 to 24,15.807559336419411 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.807559336419411 to 30,18.93571885017911 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.93571885017911 to 32,19.978436967572236 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,19.978436967572236 to 34,21.02115508496536 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.02115508496536 to 36,22.063873202358486 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.063873202358486 to 38,23.10659131975161 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.10659131975161 to 40,24.149309437144737 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.149309437144737 to 42,25.192027554537862 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.192027554537862 to 44,26.281468174167887 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.281468174167887 to 46,27.562717893160862 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.562717893160862 to 48,29.116533765799723 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.116533765799723 to 48.531,29.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-afbca0e315034e47-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 185, cobyla, J1 + J2 = 7370.107 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 185, cobyla, J1 + J2 = 7370.107 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 185, cobyla, J1 + J2 = 7370.107 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8183803172262816 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8183803172262816 to 6,3.821048161579403 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821048161579403 to 8,4.823716005932524 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.823716005932524 to 10,5.826383850285645 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.826383850285645 to 12,6.829051694638766 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.829051694638766 to 14,7.831719538991887 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.831719538991887 to 16,8.834387383345009 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.834387383345009 to 18,9.837055227698128 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.837055227698128 to 20,10.839723072051248 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.839723072051248 to 22,11.842390916404367 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.842390916404367 to 24,12.845058760757489 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.845058760757489 to 30,15.853062605597417 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.853062605597417 to 32,16.856406379990148 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.856406379990148 to 34,17.859750466558538 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.859750466558538 to 36,18.863094553126928 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.863094553126928 to 38,19.86643863969532 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86643863969532 to 40,20.87731729258568 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.87731729258568 to 42,21.976205828282225 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.976205828282225 to 44,23.20210942354661 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.20210942354661 to 46,24.58398620595563 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.58398620595563 to 48,26.1643276830835 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.1643276830835 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.0833333333333335 to 2,4.344756403260315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.344756403260315 to 4,5.390966060954247 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.390966060954247 to 6,6.437175718648179 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.437175718648179 to 8,7.483385376342111 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.483385376342111 to 10,8.529595034036044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.529595034036044 to 12,9.575804691729976 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.575804691729976 to 14,10.622014349423909 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.622014349423909 to 16,11.66822400711784 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.66822400711784 to 18,12.714433664811772 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.714433664811772 to 20,13.760643322505704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.760643322505704 to 22,14.806852980199636 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.806852980199636 to 24,15.853062605597419 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.853062605597419 to 30,18.990098698674558 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.990098698674558 to 32,20.035777385607858 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.035777385607858 to 34,21.08145607254116 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.08145607254116 to 36,22.12713475947446 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.12713475947446 to 38,23.17281344640776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.17281344640776 to 40,24.21849213334106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.21849213334106 to 42,25.264170820274362 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.264170820274362 to 44,26.356156781525318 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.356156781525318 to 46,27.64050679214914 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.64050679214914 to 48,29.19877411642509 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.19877411642509 to 48.531,29.809072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 185, cobyla, J1 + J2 = 7370.107 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.8183803172262816 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.8183803172262816 to 6,3.821048161579403 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821048161579403 to 8,4.823716005932524 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.823716005932524 to 10,5.826383850285645 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.826383850285645 to 12,6.829051694638766 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.829051694638766 to 14,7.831719538991887 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.831719538991887 to 16,8.834387383345009 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.834387383345009 to 18,9.837055227698128 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.837055227698128 to 20,10.839723072051248 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.839723072051248 to 22,11.842390916404367 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.842390916404367 to 24,12.845058760757489 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.845058760757489 to 30,15.853062605597417 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.853062605597417 to 32,16.856406379990148 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.856406379990148 to 34,17.859750466558538 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.859750466558538 to 36,18.863094553126928 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.863094553126928 to 38,19.86643863969532 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86643863969532 to 40,20.87731729258568 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.87731729258568 to 42,21.976205828282225 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.976205828282225 to 44,23.20210942354661 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.20210942354661 to 46,24.58398620595563 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.58398620595563 to 48,26.1643276830835 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.1643276830835 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.0833333333333335 to 2,4.344756403260315 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.344756403260315 to 4,5.390966060954247 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.390966060954247 to 6,6.437175718648179 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.437175718648179 to 8,7.483385376342111 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.483385376342111 to 10,8.529595034036044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.529595034036044 to 12,9.575804691729976 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.575804691729976 to 14,10.622014349423909 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.622014349423909 to 16,11.66822400711784 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.66822400711784 to 18,12.714433664811772 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.714433664811772 to 20,13.760643322505704 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.760643322505704 to 22,14.806852980199636 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.806852980199636 to 24,15.853062605597419 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.853062605597419 to 30,18.990098698674558 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,18.990098698674558 to 32,20.035777385607858 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.035777385607858 to 34,21.08145607254116 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.08145607254116 to 36,22.12713475947446 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.12713475947446 to 38,23.17281344640776 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.17281344640776 to 40,24.21849213334106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.21849213334106 to 42,25.264170820274362 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.264170820274362 to 44,26.356156781525318 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.356156781525318 to 46,27.64050679214914 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.64050679214914 to 48,29.19877411642509 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.19877411642509 to 48.531,29.809072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-f58e91b770cb9b35-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 186, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 186, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 186, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.1 to 2,4.361231885504049 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.361231885504049 to 4,5.407164228412714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.407164228412714 to 6,6.453096571321381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.453096571321381 to 8,7.499028914230047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.499028914230047 to 10,8.544961257138713 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.544961257138713 to 12,9.590893600047378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.590893600047378 to 14,10.636825942956046 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.636825942956046 to 16,11.682758285864711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.682758285864711 to 18,12.728690628773377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.728690628773377 to 20,13.774622971682044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.774622971682044 to 22,14.82055531459071 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.82055531459071 to 24,15.866487657499375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.866487657499375 to 30,19.004284686225375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.004284686225375 to 32,20.05021702913404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.05021702913404 to 34,21.096149372042703 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.096149372042703 to 36,22.14208171495137 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.14208171495137 to 38,23.188014057860034 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.188014057860034 to 40,24.233946400768698 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.233946400768698 to 42,25.279878743677365 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.279878743677365 to 44,26.372082799507414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.372082799507414 to 46,27.65669824697644 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.65669824697644 to 48,29.21534694771093 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.21534694771093 to 48.531,29.825738826862388 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 186, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.1 to 2,4.361231885504049 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.361231885504049 to 4,5.407164228412714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.407164228412714 to 6,6.453096571321381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.453096571321381 to 8,7.499028914230047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.499028914230047 to 10,8.544961257138713 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.544961257138713 to 12,9.590893600047378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.590893600047378 to 14,10.636825942956046 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.636825942956046 to 16,11.682758285864711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.682758285864711 to 18,12.728690628773377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.728690628773377 to 20,13.774622971682044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.774622971682044 to 22,14.82055531459071 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.82055531459071 to 24,15.866487657499375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.866487657499375 to 30,19.004284686225375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.004284686225375 to 32,20.05021702913404 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.05021702913404 to 34,21.096149372042703 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.096149372042703 to 36,22.14208171495137 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.14208171495137 to 38,23.188014057860034 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.188014057860034 to 40,24.233946400768698 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.233946400768698 to 42,25.279878743677365 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.279878743677365 to 44,26.372082799507414 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.372082799507414 to 46,27.65669824697644 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.65669824697644 to 48,29.21534694771093 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.21534694771093 to 48.531,29.825738826862388 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-878c3e541828a60b-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 190, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 190, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 190, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.1666666666666665 to 2,4.427898552170715 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.427898552170715 to 4,5.473830895079382 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.473830895079382 to 6,6.519763237988047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.519763237988047 to 8,7.565695580896714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.565695580896714 to 10,8.61162792380538 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.61162792380538 to 12,9.657560266714047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.657560266714047 to 14,10.703492609622712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.703492609622712 to 16,11.749424952531378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.749424952531378 to 18,12.795357295440045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.795357295440045 to 20,13.84128963834871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.84128963834871 to 22,14.887221981257376 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.887221981257376 to 24,15.933154324166043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.933154324166043 to 30,19.070951352892042 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.070951352892042 to 32,20.116883695800706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.116883695800706 to 34,21.16281603870937 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.16281603870937 to 36,22.208748381618037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.208748381618037 to 38,23.2546807245267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.2546807245267 to 40,24.300613067435368 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.300613067435368 to 42,25.34654541034403 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.34654541034403 to 44,26.43874946617408 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.43874946617408 to 46,27.723364913643106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.723364913643106 to 48,29.282013614377597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.282013614377597 to 48.531,29.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 190, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.1666666666666665 to 2,4.427898552170715 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.427898552170715 to 4,5.473830895079382 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.473830895079382 to 6,6.519763237988047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.519763237988047 to 8,7.565695580896714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.565695580896714 to 10,8.61162792380538 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.61162792380538 to 12,9.657560266714047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.657560266714047 to 14,10.703492609622712 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.703492609622712 to 16,11.749424952531378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.749424952531378 to 18,12.795357295440045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.795357295440045 to 20,13.84128963834871 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,13.84128963834871 to 22,14.887221981257376 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,14.887221981257376 to 24,15.933154324166043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,15.933154324166043 to 30,19.070951352892042 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.070951352892042 to 32,20.116883695800706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.116883695800706 to 34,21.16281603870937 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.16281603870937 to 36,22.208748381618037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.208748381618037 to 38,23.2546807245267 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.2546807245267 to 40,24.300613067435368 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.300613067435368 to 42,25.34654541034403 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.34654541034403 to 44,26.43874946617408 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.43874946617408 to 46,27.723364913643106 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.723364913643106 to 48,29.282013614377597 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.282013614377597 to 48.531,29.892405493529054 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-2e39f76ceb2cca65-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 200, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 200, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 200, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.3333333333333335 to 2,4.594565218837382 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.594565218837382 to 4,5.640497561746048 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.640497561746048 to 6,6.686429904654714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.686429904654714 to 8,7.732362247563381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.732362247563381 to 10,8.778294590472047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.778294590472047 to 12,9.824226933380713 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.824226933380713 to 14,10.870159276289378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.870159276289378 to 16,11.916091619198045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.916091619198045 to 18,12.962023962106711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.962023962106711 to 20,14.007956305015377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,14.007956305015377 to 22,15.053888647924044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,15.053888647924044 to 24,16.099820990832708 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,16.099820990832708 to 30,19.237618019558706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.237618019558706 to 32,20.283550362467373 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.283550362467373 to 34,21.329482705376037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.329482705376037 to 36,22.375415048284705 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.375415048284705 to 38,23.42134739119337 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.42134739119337 to 40,24.467279734102032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.467279734102032 to 42,25.513212077010696 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.513212077010696 to 44,26.605416132840745 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.605416132840745 to 46,27.890031580309774 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.890031580309774 to 48,29.448680281044265 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.448680281044265 to 48.531,30.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 200, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,3.3333333333333335 to 2,4.594565218837382 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,4.594565218837382 to 4,5.640497561746048 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,5.640497561746048 to 6,6.686429904654714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,6.686429904654714 to 8,7.732362247563381 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,7.732362247563381 to 10,8.778294590472047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,8.778294590472047 to 12,9.824226933380713 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,9.824226933380713 to 14,10.870159276289378 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,10.870159276289378 to 16,11.916091619198045 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,11.916091619198045 to 18,12.962023962106711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,12.962023962106711 to 20,14.007956305015377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,14.007956305015377 to 22,15.053888647924044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,15.053888647924044 to 24,16.099820990832708 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,16.099820990832708 to 30,19.237618019558706 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.237618019558706 to 32,20.283550362467373 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.283550362467373 to 34,21.329482705376037 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.329482705376037 to 36,22.375415048284705 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,22.375415048284705 to 38,23.42134739119337 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,23.42134739119337 to 40,24.467279734102032 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,24.467279734102032 to 42,25.513212077010696 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,25.513212077010696 to 44,26.605416132840745 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,26.605416132840745 to 46,27.890031580309774 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,27.890031580309774 to 48,29.448680281044265 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,29.448680281044265 to 48.531,30.059072160195722 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-f3f8dfd6c0c2fd75-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

set terminal pngcairo size 1000,820 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-speed.png"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 240, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output
set terminal svg size 1000,820 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-speed.svg"
reset
set multiplot
set lmargin 10
set rmargin 3
set origin 0,0.3
set size 1,0.7
set title "Speed profiles v(x): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 240, cobyla, J1 + J2 = 7370.106 J/kg"
unset xlabel
set ylabel "speed [km/h]"
set grid
set key top right
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 0 using 1:2 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 1 using 1:2 with lines linewidth 2 linecolor rgb "#d9641e" title "follower", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-line.dat" index 0 using 1:2 with steps linewidth 1.5 dashtype 2 linecolor rgb "#b00000" title "speed limit"
unset title
unset arrow
set origin 0,0
set size 1,0.3
set xlabel "distance [km]"
set ylabel "gradient [per mille]"
set yrange [*:*]
set offsets 0, 0, graph 0.12, graph 0.12
set key top right
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-line.dat" index 1 using 1:2 with steps linewidth 1.5 linecolor rgb "#4d4d4d" title "gradient (uphill > 0)", 0 with lines dashtype 3 linecolor rgb "#808080" notitle
unset multiplot
unset output

set terminal pngcairo size 1000,800 noenhanced font "sans,10"
set output "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-time-distance.png"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 240, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,4 to 2,5.261231885504047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,5.261231885504047 to 4,6.307164228412714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,6.307164228412714 to 6,7.353096571321379 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,7.353096571321379 to 8,8.399028914230046 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,8.399028914230046 to 10,9.444961257138711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,9.444961257138711 to 12,10.490893600047377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,10.490893600047377 to 14,11.536825942956044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,11.536825942956044 to 16,12.58275828586471 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,12.58275828586471 to 18,13.628690628773375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,13.628690628773375 to 20,14.674622971682043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,14.674622971682043 to 22,15.720555314590708 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,15.720555314590708 to 24,16.766487657499376 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,16.766487657499376 to 30,19.904284686225374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.904284686225374 to 32,20.950217029134038 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.950217029134038 to 34,21.9961493720427 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.9961493720427 to 36,23.042081714951372 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,23.042081714951372 to 38,24.088014057860036 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,24.088014057860036 to 40,25.1339464007687 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,25.1339464007687 to 42,26.179878743677364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,26.179878743677364 to 44,27.272082799507412 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,27.272082799507412 to 46,28.556698246976442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,28.556698246976442 to 48,30.11534694771093 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,30.11534694771093 to 48.531,30.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output
set terminal svg size 1000,800 noenhanced font "sans,10" background "white"
set output "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-time-distance.svg"
reset
set title "Time-distance diagram (boxes: signal sections occupied): 00_var_gradient_plus_5-NL_Intercity_VIRM6-CH_Stadler_FLIRT_TPF, follower.depart = 240, cobyla, J1 + J2 = 7370.106 J/kg"
set xlabel "distance [km]"
set ylabel "time [min]"
set grid
set key outside bottom center horizontal
set yrange [*:*] reverse
set xrange [0:48.531]
set arrow from 0, graph 0 to 0, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 4, graph 0 to 4, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 6, graph 0 to 6, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 8, graph 0 to 8, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 10, graph 0 to 10, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 12, graph 0 to 12, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 14, graph 0 to 14, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 16, graph 0 to 16, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 18, graph 0 to 18, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 20, graph 0 to 20, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 22, graph 0 to 22, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 24, graph 0 to 24, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 30, graph 0 to 30, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 32, graph 0 to 32, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 34, graph 0 to 34, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 36, graph 0 to 36, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 38, graph 0 to 38, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 40, graph 0 to 40, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 42, graph 0 to 42, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 44, graph 0 to 44, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 46, graph 0 to 46, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48, graph 0 to 48, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set arrow from 48.531, graph 0 to 48.531, graph 1 nohead dashtype 3 linecolor rgb "#808080"
set object 1 rectangle from 0,0 to 2,1.7868188852849527 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 2 rectangle from 2,1.7868188852849527 to 4,2.818522482515946 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 3 rectangle from 4,2.818522482515946 to 6,3.821479162979355 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 4 rectangle from 6,3.821479162979355 to 8,4.824435843442763 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 5 rectangle from 8,4.824435843442763 to 10,5.827392523906172 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 6 rectangle from 10,5.827392523906172 to 12,6.830349204369581 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 7 rectangle from 12,6.830349204369581 to 14,7.833305884832989 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 8 rectangle from 14,7.833305884832989 to 16,8.836262565296398 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 9 rectangle from 16,8.836262565296398 to 18,9.839219245759805 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 10 rectangle from 18,9.839219245759805 to 20,10.842175926223213 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 11 rectangle from 20,10.842175926223213 to 22,11.845132606686622 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 12 rectangle from 22,11.845132606686622 to 24,12.84808928715003 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 13 rectangle from 24,12.84808928715003 to 30,15.856959328540256 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 14 rectangle from 30,15.856959328540256 to 32,16.859916009003665 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 15 rectangle from 32,16.859916009003665 to 34,17.86287268946707 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 16 rectangle from 34,17.86287268946707 to 36,18.865829369930477 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 17 rectangle from 36,18.865829369930477 to 38,19.86878605039389 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 18 rectangle from 38,19.86878605039389 to 40,20.879312667290687 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 19 rectangle from 40,20.879312667290687 to 42,21.97786754604156 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 20 rectangle from 42,21.97786754604156 to 44,23.203367374880138 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 21 rectangle from 44,23.203367374880138 to 46,24.584740797056718 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 22 rectangle from 46,24.584740797056718 to 48,26.164428084103236 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 23 rectangle from 48,26.164428084103236 to 48.531,26.858964527490304 fillcolor rgb "#1f5fa8" fillstyle transparent solid 0.25 border linecolor rgb "#1f5fa8" behind
set object 24 rectangle from 0,4 to 2,5.261231885504047 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 25 rectangle from 2,5.261231885504047 to 4,6.307164228412714 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 26 rectangle from 4,6.307164228412714 to 6,7.353096571321379 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 27 rectangle from 6,7.353096571321379 to 8,8.399028914230046 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 28 rectangle from 8,8.399028914230046 to 10,9.444961257138711 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 29 rectangle from 10,9.444961257138711 to 12,10.490893600047377 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 30 rectangle from 12,10.490893600047377 to 14,11.536825942956044 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 31 rectangle from 14,11.536825942956044 to 16,12.58275828586471 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 32 rectangle from 16,12.58275828586471 to 18,13.628690628773375 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 33 rectangle from 18,13.628690628773375 to 20,14.674622971682043 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 34 rectangle from 20,14.674622971682043 to 22,15.720555314590708 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 35 rectangle from 22,15.720555314590708 to 24,16.766487657499376 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 36 rectangle from 24,16.766487657499376 to 30,19.904284686225374 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 37 rectangle from 30,19.904284686225374 to 32,20.950217029134038 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 38 rectangle from 32,20.950217029134038 to 34,21.9961493720427 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 39 rectangle from 34,21.9961493720427 to 36,23.042081714951372 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 40 rectangle from 36,23.042081714951372 to 38,24.088014057860036 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 41 rectangle from 38,24.088014057860036 to 40,25.1339464007687 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 42 rectangle from 40,25.1339464007687 to 42,26.179878743677364 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 43 rectangle from 42,26.179878743677364 to 44,27.272082799507412 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 44 rectangle from 44,27.272082799507412 to 46,28.556698246976442 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 45 rectangle from 46,28.556698246976442 to 48,30.11534694771093 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
set object 46 rectangle from 48,30.11534694771093 to 48.531,30.725738826862386 fillcolor rgb "#d9641e" fillstyle transparent solid 0.25 border linecolor rgb "#d9641e" behind
plot "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 0 using 1:3 with lines linewidth 2 linecolor rgb "#1f5fa8" title "leader t(x)", "00_var_gradient_plus_5-N-cobyla-66bd5c99e8288f45-profile.dat" index 1 using 1:3 with lines linewidth 2 linecolor rgb "#d9641e" title "follower t(x)", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#1f5fa8" title "section occupied by the leader", NaN with boxes fillstyle transparent solid 0.25 linecolor rgb "#d9641e" title "section occupied by the follower"
unset output

