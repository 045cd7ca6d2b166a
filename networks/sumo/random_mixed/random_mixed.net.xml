<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="390.83,621.23" convBoundary="0.00,0.00,806.51,1064.83" origBoundary="-390.83,-621.23,415.68,443.60" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="7.74" length="15.69" shape="388.88,641.48 387.66,635.73 385.90,631.99 383.63,630.24 380.83,630.49"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="29.94" shape="388.88,641.48 387.34,632.49 386.39,626.14 386.77,619.92 389.22,611.32"/>
        <lane id=":1_1_1" index="1" disallow="pedestrian" speed="13.89" length="29.94" shape="392.05,641.02 390.56,632.47 389.61,626.45 389.92,620.56 392.24,612.38"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="8.69" length="2.84" shape="392.05,641.02 392.29,638.20"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="8.69" length="22.99" shape="392.29,638.20 392.65,633.92 396.20,629.35 401.80,627.88 408.56,630.11"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="6.20" length="12.35" shape="405.24,635.58 401.73,634.00 399.42,634.22 398.30,636.26 398.39,640.11"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.79" shape="405.24,635.58 398.15,631.89 391.72,629.81 385.95,629.34 380.83,630.49"/>
        <lane id=":1_5_1" index="1" disallow="pedestrian" speed="13.89" length="28.76" shape="406.90,632.84 399.12,628.83 391.98,626.60 385.48,626.17 379.62,627.53"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="11.80" length="5.11" shape="406.90,632.84 402.72,629.91"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="11.80" length="21.89" shape="402.72,629.91 399.23,627.47 394.23,622.27 391.90,617.24 392.24,612.38"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="9.81" length="18.41" shape="398.28,614.50 398.41,617.05 400.45,620.04 404.38,623.48 410.22,627.37"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="13.89" length="26.87" shape="398.28,614.50 396.25,621.82 396.06,627.08 397.01,632.46 398.39,640.11"/>
        <lane id=":1_9_1" index="1" disallow="pedestrian" speed="13.89" length="26.87" shape="395.26,613.44 393.09,621.19 392.83,626.77 393.78,632.46 395.22,640.57"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.68" shape="395.26,613.44 393.59,616.72"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="13.89" length="17.98" shape="393.59,616.72 393.10,617.70 389.77,621.46 385.28,624.74 379.62,627.53"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="12.55" length="16.26" shape="377.21,621.60 381.64,619.46 385.12,617.03 387.64,614.32 389.22,611.32"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="13.89" length="31.74" shape="378.42,624.56 385.01,622.99 392.23,623.39 400.08,625.76 408.56,630.11"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="10.22" length="7.70" shape="378.42,624.56 385.60,623.30 385.95,623.50"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="10.22" length="20.57" shape="385.95,623.50 390.41,626.03 393.43,632.03 395.22,640.57"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" disallow="pedestrian" speed="6.17" length="11.35" shape="509.47,704.61 506.91,702.33 504.72,701.84 502.88,703.13 501.39,706.22"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.47" shape="509.47,704.61 504.93,699.12 501.73,695.38 498.08,692.17 492.19,688.29"/>
        <lane id=":10_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.47" shape="511.89,702.52 507.15,696.81 503.81,692.92 500.00,689.59 493.84,685.55"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" disallow="pedestrian" speed="13.89" length="26.49" shape="497.16,680.08 503.82,684.43 507.97,688.01 511.61,692.19 516.74,698.35"/>
        <lane id=":10_3_1" index="1" disallow="pedestrian" speed="13.89" length="26.49" shape="495.50,682.82 501.91,687.01 505.89,690.47 509.38,694.50 514.32,700.43"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" disallow="pedestrian" speed="11.32" length="3.61" shape="495.50,682.82 498.07,685.36"/>
    </edge>
    <edge id=":10_9" function="internal">
        <lane id=":10_9_0" index="0" disallow="pedestrian" speed="11.32" length="20.69" shape="498.07,685.36 498.87,686.15 500.47,691.00 500.29,697.35 498.35,705.22"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" disallow="pedestrian" speed="9.20" length="15.78" shape="492.27,703.23 493.79,697.64 494.28,693.28 493.75,690.17 492.19,688.29"/>
        <lane id=":10_6_1" index="1" disallow="pedestrian" speed="10.31" length="20.03" shape="495.31,704.23 497.04,697.50 497.38,692.14 496.31,688.16 493.84,685.55"/>
    </edge>
    <edge id=":10_8" function="internal">
        <lane id=":10_8_0" index="0" disallow="pedestrian" speed="9.15" length="26.72" shape="495.31,704.23 498.80,696.96 503.13,693.91 508.31,695.07 514.32,700.43"/>
    </edge>
    <edge id=":101_0" function="internal">
        <lane id=":101_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.85" shape="345.73,516.21 341.92,518.88 338.45,523.16 335.31,529.05 332.51,536.55"/>
    </edge>
    <edge id=":101_1" function="internal">
        <lane id=":101_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.62" shape="345.73,516.21 317.37,528.02"/>
        <lane id=":101_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.62" shape="344.37,513.31 316.21,525.04"/>
    </edge>
    <edge id=":101_3" function="internal">
        <lane id=":101_3_0" index="0" disallow="pedestrian" speed="9.21" length="5.69" shape="344.37,513.31 339.10,514.92 338.92,514.90"/>
    </edge>
    <edge id=":101_16" function="internal">
        <lane id=":101_16_0" index="0" disallow="pedestrian" speed="9.21" length="14.27" shape="338.92,514.90 334.66,514.41 331.06,511.76 328.29,506.99"/>
    </edge>
    <edge id=":101_4" function="internal">
        <lane id=":101_4_0" index="0" disallow="pedestrian" speed="6.45" length="9.22" shape="334.22,504.60 335.50,506.80 337.17,508.02 339.22,508.26 341.65,507.52"/>
    </edge>
    <edge id=":101_5" function="internal">
        <lane id=":101_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.99" shape="334.22,504.60 336.96,513.45 337.17,520.43 335.48,527.49 332.51,536.55"/>
        <lane id=":101_5_1" index="1" disallow="pedestrian" speed="13.89" length="31.99" shape="331.26,505.80 333.96,514.29 334.14,520.55 332.43,526.88 329.46,535.59"/>
    </edge>
    <edge id=":101_7" function="internal">
        <lane id=":101_7_0" index="0" disallow="pedestrian" speed="10.88" length="4.42" shape="331.26,505.80 331.90,510.17"/>
    </edge>
    <edge id=":101_17" function="internal">
        <lane id=":101_17_0" index="0" disallow="pedestrian" speed="10.88" length="22.98" shape="331.90,510.17 332.07,511.35 329.83,516.41 324.55,520.97 316.21,525.04"/>
    </edge>
    <edge id=":101_8" function="internal">
        <lane id=":101_8_0" index="0" disallow="pedestrian" speed="8.72" length="17.21" shape="313.90,519.07 319.74,516.40 323.59,513.70 325.45,510.96 325.32,508.19"/>
    </edge>
    <edge id=":101_9" function="internal">
        <lane id=":101_9_0" index="0" disallow="pedestrian" speed="13.89" length="30.17" shape="313.90,519.07 341.65,507.52"/>
        <lane id=":101_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.17" shape="315.05,522.05 343.01,510.42"/>
    </edge>
    <edge id=":101_11" function="internal">
        <lane id=":101_11_0" index="0" disallow="pedestrian" speed="8.70" length="2.95" shape="315.05,522.05 317.97,521.63"/>
    </edge>
    <edge id=":101_18" function="internal">
        <lane id=":101_18_0" index="0" disallow="pedestrian" speed="8.70" length="22.81" shape="317.97,521.63 322.09,521.02 327.34,523.41 330.05,528.50 329.46,535.59"/>
    </edge>
    <edge id=":101_12" function="internal">
        <lane id=":101_12_0" index="0" disallow="pedestrian" speed="6.20" length="12.27" shape="323.36,533.65 324.06,529.90 323.30,527.71 321.07,527.09 317.37,528.02"/>
    </edge>
    <edge id=":101_13" function="internal">
        <lane id=":101_13_0" index="0" disallow="pedestrian" speed="13.89" length="27.59" shape="323.36,533.65 325.97,526.20 327.58,520.80 327.57,515.45 325.32,508.19"/>
        <lane id=":101_13_1" index="1" disallow="pedestrian" speed="13.89" length="27.59" shape="326.41,534.62 329.20,526.54 330.86,520.67 330.77,514.87 328.29,506.99"/>
    </edge>
    <edge id=":101_15" function="internal">
        <lane id=":101_15_0" index="0" disallow="pedestrian" speed="13.89" length="10.80" shape="326.41,534.62 329.74,525.88 330.45,524.61"/>
    </edge>
    <edge id=":101_19" function="internal">
        <lane id=":101_19_0" index="0" disallow="pedestrian" speed="13.89" length="19.30" shape="330.45,524.61 333.62,518.93 338.04,513.77 343.01,510.42"/>
    </edge>
    <edge id=":103_0" function="internal">
        <lane id=":103_0_0" index="0" disallow="pedestrian" speed="13.89" length="34.75" shape="599.52,782.02 565.32,787.68"/>
        <lane id=":103_0_1" index="1" disallow="pedestrian" speed="13.89" length="34.75" shape="599.08,778.85 564.70,784.54"/>
    </edge>
    <edge id=":103_2" function="internal">
        <lane id=":103_2_0" index="0" disallow="pedestrian" speed="13.89" length="5.62" shape="599.08,778.85 593.47,779.06"/>
    </edge>
    <edge id=":103_3" function="internal">
        <lane id=":103_3_0" index="0" disallow="pedestrian" speed="8.75" length="3.06" shape="599.08,778.85 596.03,778.62"/>
    </edge>
    <edge id=":103_16" function="internal">
        <lane id=":103_16_0" index="0" disallow="pedestrian" speed="13.89" length="28.05" shape="593.47,779.06 589.98,779.20 581.87,777.57 574.74,773.96 568.60,768.39"/>
    </edge>
    <edge id=":103_17" function="internal">
        <lane id=":103_17_0" index="0" disallow="pedestrian" speed="8.75" length="22.37" shape="596.03,778.62 592.04,778.32 587.48,774.97 585.91,769.53 587.84,762.74"/>
    </edge>
    <edge id=":103_4" function="internal">
        <lane id=":103_4_0" index="0" disallow="pedestrian" speed="6.18" length="11.91" shape="593.49,765.76 592.18,769.18 592.53,771.45 594.53,772.56 598.20,772.51"/>
    </edge>
    <edge id=":103_5" function="internal">
        <lane id=":103_5_0" index="0" disallow="pedestrian" speed="13.89" length="36.91" shape="593.49,765.76 588.06,774.00 581.55,780.40 573.97,784.96 565.32,787.68"/>
        <lane id=":103_5_1" index="1" disallow="pedestrian" speed="13.89" length="34.07" shape="590.67,764.25 585.64,771.89 579.64,777.81 572.66,782.03 564.70,784.54"/>
    </edge>
    <edge id=":103_7" function="internal">
        <lane id=":103_7_0" index="0" disallow="pedestrian" speed="9.82" length="28.06" shape="590.67,764.25 585.88,770.87 580.48,773.99 574.65,773.28 568.60,768.39"/>
    </edge>
    <edge id=":103_8" function="internal">
        <lane id=":103_8_0" index="0" disallow="pedestrian" speed="7.34" length="15.12" shape="573.45,764.21 576.48,766.71 579.42,767.05 582.27,765.22 585.02,761.24"/>
    </edge>
    <edge id=":103_9" function="internal">
        <lane id=":103_9_0" index="0" disallow="pedestrian" speed="13.89" length="27.27" shape="573.45,764.21 578.38,768.66 584.15,771.53 590.75,772.81 598.20,772.51"/>
        <lane id=":103_9_1" index="1" disallow="pedestrian" speed="13.89" length="30.46" shape="571.02,766.30 576.56,771.31 583.01,774.55 590.37,776.00 598.64,775.68"/>
    </edge>
    <edge id=":103_11" function="internal">
        <lane id=":103_11_0" index="0" disallow="pedestrian" speed="9.14" length="26.26" shape="571.02,766.30 575.32,772.90 575.70,778.14 572.16,782.02 564.70,784.54"/>
    </edge>
    <edge id=":103_12" function="internal">
        <lane id=":103_12_0" index="0" disallow="pedestrian" speed="6.18" length="11.20" shape="563.47,778.26 566.66,777.18 568.17,775.52 568.01,773.29 566.17,770.47"/>
    </edge>
    <edge id=":103_13" function="internal">
        <lane id=":103_13_0" index="0" disallow="pedestrian" speed="13.89" length="29.84" shape="563.47,778.26 571.73,775.97 578.55,772.62 583.92,768.21 587.84,762.74"/>
    </edge>
    <edge id=":103_14" function="internal">
        <lane id=":103_14_0" index="0" disallow="pedestrian" speed="13.89" length="35.11" shape="563.47,778.26 598.20,772.51"/>
        <lane id=":103_14_1" index="1" disallow="pedestrian" speed="13.89" length="35.11" shape="564.09,781.40 598.64,775.68"/>
    </edge>
    <edge id=":107_0" function="internal">
        <lane id=":107_0_0" index="0" disallow="pedestrian" speed="13.89" length="26.78" shape="461.08,812.62 459.78,804.92 457.76,799.89 454.66,795.25 450.12,788.70"/>
    </edge>
    <edge id=":107_1" function="internal">
        <lane id=":107_1_0" index="0" disallow="pedestrian" speed="13.89" length="30.43" shape="461.08,812.62 460.56,803.61 461.34,797.26 463.30,791.03 466.32,782.39"/>
        <lane id=":107_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.43" shape="464.27,812.28 463.75,803.57 464.50,797.59 466.41,791.73 469.36,783.39"/>
    </edge>
    <edge id=":107_3" function="internal">
        <lane id=":107_3_0" index="0" disallow="pedestrian" speed="10.62" length="4.25" shape="464.27,812.28 464.73,808.05"/>
    </edge>
    <edge id=":107_16" function="internal">
        <lane id=":107_16_0" index="0" disallow="pedestrian" speed="10.62" length="19.87" shape="464.73,808.05 464.82,807.20 467.72,803.08 472.95,799.93 480.51,797.74"/>
    </edge>
    <edge id=":107_4" function="internal">
        <lane id=":107_4_0" index="0" disallow="pedestrian" speed="8.36" length="14.57" shape="481.74,804.02 476.66,805.35 473.12,807.05 471.11,809.13 470.63,811.58"/>
    </edge>
    <edge id=":107_5" function="internal">
        <lane id=":107_5_0" index="0" disallow="pedestrian" speed="13.89" length="37.47" shape="481.74,804.02 472.56,804.47 464.24,802.07 456.76,796.81 450.12,788.70"/>
        <lane id=":107_5_1" index="1" disallow="pedestrian" speed="13.89" length="33.65" shape="481.12,800.88 472.95,801.26 465.51,799.07 458.79,794.30 452.80,786.95"/>
    </edge>
    <edge id=":107_7" function="internal">
        <lane id=":107_7_0" index="0" disallow="pedestrian" speed="9.25" length="26.86" shape="481.12,800.88 473.93,800.66 469.57,797.15 468.04,791.13 469.36,783.39"/>
    </edge>
    <edge id=":107_8" function="internal">
        <lane id=":107_8_0" index="0" disallow="pedestrian" speed="6.72" length="13.50" shape="475.44,785.38 474.40,790.00 474.79,793.07 476.62,794.61 479.90,794.60"/>
    </edge>
    <edge id=":107_9" function="internal">
        <lane id=":107_9_0" index="0" disallow="pedestrian" speed="13.89" length="27.71" shape="475.44,785.38 472.74,792.95 470.94,798.26 470.19,803.68 470.63,811.58"/>
        <lane id=":107_9_1" index="1" disallow="pedestrian" speed="13.89" length="27.71" shape="472.40,784.39 469.57,792.34 467.72,797.93 466.97,803.63 467.45,811.93"/>
    </edge>
    <edge id=":107_11" function="internal">
        <lane id=":107_11_0" index="0" disallow="pedestrian" speed="8.70" length="3.59" shape="472.40,784.39 470.55,787.46"/>
    </edge>
    <edge id=":107_17" function="internal">
        <lane id=":107_17_0" index="0" disallow="pedestrian" speed="8.70" length="22.17" shape="470.55,787.46 468.74,790.48 463.57,793.03 457.91,791.90 452.80,786.95"/>
    </edge>
    <edge id=":107_12" function="internal">
        <lane id=":107_12_0" index="0" disallow="pedestrian" speed="6.20" length="12.27" shape="458.17,783.46 460.62,786.38 462.80,787.18 464.70,785.85 466.32,782.39"/>
    </edge>
    <edge id=":107_13" function="internal">
        <lane id=":107_13_0" index="0" disallow="pedestrian" speed="13.09" length="28.09" shape="458.17,783.46 463.60,790.56 469.14,795.30 474.77,797.69 480.51,797.74"/>
    </edge>
    <edge id=":107_14" function="internal">
        <lane id=":107_14_0" index="0" disallow="pedestrian" speed="13.89" length="30.53" shape="458.17,783.46 463.34,791.06 466.86,796.64 469.14,802.66 470.63,811.58"/>
        <lane id=":107_14_1" index="1" disallow="pedestrian" speed="13.89" length="30.53" shape="455.49,785.21 460.50,792.51 463.87,797.71 466.03,803.34 467.45,811.93"/>
    </edge>
    <edge id=":114_0" function="internal">
        <lane id=":114_0_0" index="0" disallow="pedestrian" speed="7.09" length="11.19" shape="502.64,311.96 500.12,311.65 497.99,312.55 496.24,314.66 494.87,317.98"/>
    </edge>
    <edge id=":114_1" function="internal">
        <lane id=":114_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.73" shape="502.64,311.96 496.38,309.98 491.96,309.03 487.43,308.73 480.84,308.65"/>
        <lane id=":114_1_1" index="1" disallow="pedestrian" speed="13.89" length="22.73" shape="503.67,308.93 497.12,306.85 492.50,305.86 487.76,305.53 480.88,305.45"/>
    </edge>
    <edge id=":114_3" function="internal">
        <lane id=":114_3_0" index="0" disallow="pedestrian" speed="13.24" length="4.82" shape="503.67,308.93 499.34,306.81"/>
    </edge>
    <edge id=":114_16" function="internal">
        <lane id=":114_16_0" index="0" disallow="pedestrian" speed="13.24" length="18.33" shape="499.34,306.81 498.67,306.48 494.64,302.83 491.57,297.98 489.47,291.93"/>
    </edge>
    <edge id=":114_4" function="internal">
        <lane id=":114_4_0" index="0" disallow="pedestrian" speed="11.30" length="16.70" shape="495.69,290.42 497.21,294.90 499.39,298.47 502.23,301.12 505.71,302.87"/>
    </edge>
    <edge id=":114_5" function="internal">
        <lane id=":114_5_0" index="0" disallow="pedestrian" speed="13.89" length="27.31" shape="495.69,290.42 497.49,298.52 497.98,304.27 497.12,309.99 494.87,317.98"/>
        <lane id=":114_5_1" index="1" disallow="pedestrian" speed="13.89" length="27.31" shape="492.58,291.17 494.27,298.78 494.73,304.18 493.92,309.55 491.80,317.06"/>
    </edge>
    <edge id=":114_7" function="internal">
        <lane id=":114_7_0" index="0" disallow="pedestrian" speed="9.16" length="5.62" shape="492.58,291.17 493.10,296.76"/>
    </edge>
    <edge id=":114_17" function="internal">
        <lane id=":114_17_0" index="0" disallow="pedestrian" speed="9.16" length="16.91" shape="493.10,296.76 493.16,297.48 491.41,301.97 487.31,304.62 480.88,305.45"/>
    </edge>
    <edge id=":114_8" function="internal">
        <lane id=":114_8_0" index="0" disallow="pedestrian" speed="6.35" length="10.19" shape="480.95,299.05 483.90,298.68 485.79,297.50 486.61,295.50 486.36,292.68"/>
    </edge>
    <edge id=":114_9" function="internal">
        <lane id=":114_9_0" index="0" disallow="pedestrian" speed="13.89" length="24.74" shape="480.95,299.05 488.43,299.14 493.58,299.51 498.60,300.60 505.71,302.87"/>
        <lane id=":114_9_1" index="1" disallow="pedestrian" speed="13.89" length="24.74" shape="480.91,302.25 488.10,302.34 493.04,302.68 497.86,303.73 504.69,305.90"/>
    </edge>
    <edge id=":114_11" function="internal">
        <lane id=":114_11_0" index="0" disallow="pedestrian" speed="9.10" length="5.03" shape="480.91,302.25 485.88,303.02"/>
    </edge>
    <edge id=":114_18" function="internal">
        <lane id=":114_18_0" index="0" disallow="pedestrian" speed="9.10" length="17.63" shape="485.88,303.02 487.32,303.24 491.27,306.04 492.77,310.65 491.80,317.06"/>
    </edge>
    <edge id=":114_12" function="internal">
        <lane id=":114_12_0" index="0" disallow="pedestrian" speed="6.26" length="10.06" shape="485.67,315.22 486.10,312.38 485.44,310.33 483.68,309.09 480.84,308.65"/>
    </edge>
    <edge id=":114_13" function="internal">
        <lane id=":114_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.88" shape="485.67,315.22 487.52,308.69 488.23,304.01 487.83,299.31 486.36,292.68"/>
        <lane id=":114_13_1" index="1" disallow="pedestrian" speed="13.89" length="23.88" shape="488.74,316.14 490.72,309.12 491.48,304.10 491.05,299.05 489.47,291.93"/>
    </edge>
    <edge id=":114_15" function="internal">
        <lane id=":114_15_0" index="0" disallow="pedestrian" speed="9.66" length="5.26" shape="488.74,316.14 490.83,311.32"/>
    </edge>
    <edge id=":114_19" function="internal">
        <lane id=":114_19_0" index="0" disallow="pedestrian" speed="9.66" length="16.47" shape="490.83,311.32 491.33,310.18 494.85,306.49 499.31,305.06 504.69,305.90"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" disallow="pedestrian" speed="13.89" length="27.93" shape="452.36,459.64 443.34,486.15"/>
        <lane id=":16_0_1" index="1" disallow="pedestrian" speed="13.89" length="27.93" shape="449.30,458.72 440.32,485.09"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" disallow="pedestrian" speed="13.89" length="3.08" shape="449.30,458.72 447.65,461.32"/>
    </edge>
    <edge id=":16_9" function="internal">
        <lane id=":16_9_0" index="0" disallow="pedestrian" speed="13.89" length="24.85" shape="447.65,461.32 447.20,462.03 442.75,465.78 435.97,469.97 426.85,474.58"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" disallow="pedestrian" speed="13.89" length="22.68" shape="424.13,468.79 432.07,464.88 437.89,461.59 441.59,458.92 443.17,456.88"/>
        <lane id=":16_3_1" index="1" disallow="pedestrian" speed="13.89" length="25.29" shape="425.49,471.69 434.02,467.42 440.32,463.68 444.39,460.48 446.23,457.80"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" disallow="pedestrian" speed="8.60" length="26.38" shape="425.49,471.69 432.56,470.31 438.05,472.69 440.97,477.91 440.32,485.09"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" disallow="pedestrian" speed="6.25" length="13.15" shape="434.28,482.97 435.22,478.88 434.52,476.60 432.18,476.14 428.21,477.48"/>
    </edge>
    <edge id=":16_7" function="internal">
        <lane id=":16_7_0" index="0" disallow="pedestrian" speed="13.89" length="27.63" shape="434.28,482.97 443.17,456.88"/>
        <lane id=":16_7_1" index="1" disallow="pedestrian" speed="13.89" length="27.63" shape="437.30,484.03 446.23,457.80"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="6.24" length="10.19" shape="406.63,721.93 404.70,719.72 402.70,718.91 400.62,719.50 398.47,721.50"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.51" shape="406.63,721.93 403.04,716.74 400.59,713.08 398.93,709.12 397.71,703.04"/>
        <lane id=":2_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.51" shape="409.31,720.18 405.94,715.34 403.62,711.94 402.03,708.26 400.88,702.58"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.73" shape="407.22,701.67 408.24,706.53 409.68,709.66 411.75,712.54 414.68,716.69"/>
        <lane id=":2_3_1" index="1" disallow="pedestrian" speed="13.89" length="17.73" shape="404.05,702.13 405.14,707.39 406.65,710.80 408.85,713.94 411.99,718.43"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="13.89" length="2.94" shape="404.05,702.13 403.91,705.06"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" disallow="pedestrian" speed="13.89" length="16.62" shape="403.91,705.06 403.88,705.58 402.48,709.62 399.85,714.25 395.98,719.48"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="12.02" length="14.34" shape="391.02,715.45 394.14,711.34 396.29,707.91 397.48,705.14 397.71,703.04"/>
        <lane id=":2_6_1" index="1" disallow="pedestrian" speed="13.04" length="16.95" shape="393.50,717.46 396.99,712.80 399.39,708.76 400.68,705.36 400.88,702.58"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="pedestrian" speed="9.10" length="23.08" shape="393.50,717.46 398.37,712.95 403.08,711.60 407.62,713.43 411.99,718.43"/>
    </edge>
    <edge id=":224_0" function="internal">
        <lane id=":224_0_0" index="0" disallow="pedestrian" speed="7.77" length="12.37" shape="86.55,895.94 85.58,893.70 83.53,892.20 80.42,891.44 76.23,891.42"/>
    </edge>
    <edge id=":224_1" function="internal">
        <lane id=":224_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.44" shape="86.55,895.94 85.15,888.66 83.70,883.79 81.70,879.08 78.65,872.29"/>
        <lane id=":224_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.44" shape="89.70,895.41 88.26,887.91 86.77,882.88 84.72,878.02 81.59,871.02"/>
    </edge>
    <edge id=":224_3" function="internal">
        <lane id=":224_3_0" index="0" disallow="pedestrian" speed="13.89" length="4.23" shape="89.70,895.41 89.62,891.18"/>
    </edge>
    <edge id=":224_15" function="internal">
        <lane id=":224_15_0" index="0" disallow="pedestrian" speed="13.89" length="22.00" shape="89.62,891.18 89.60,890.08 90.98,884.28 93.86,878.00 98.22,871.26"/>
    </edge>
    <edge id=":224_4" function="internal">
        <lane id=":224_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.14" shape="103.39,875.04 99.69,880.67 97.23,885.76 96.01,890.32 96.02,894.35"/>
    </edge>
    <edge id=":224_5" function="internal">
        <lane id=":224_5_0" index="0" disallow="pedestrian" speed="13.89" length="29.96" shape="100.80,873.15 95.41,879.35 89.47,883.93 83.00,886.89 76.00,888.23"/>
    </edge>
    <edge id=":224_6" function="internal">
        <lane id=":224_6_0" index="0" disallow="pedestrian" speed="9.14" length="8.44" shape="100.80,873.15 95.30,878.89 94.84,879.04"/>
    </edge>
    <edge id=":224_16" function="internal">
        <lane id=":224_16_0" index="0" disallow="pedestrian" speed="9.14" length="18.01" shape="94.84,879.04 90.27,880.45 85.69,877.82 81.59,871.02"/>
    </edge>
    <edge id=":224_7" function="internal">
        <lane id=":224_7_0" index="0" disallow="pedestrian" speed="6.17" length="11.26" shape="87.45,868.46 89.20,871.36 91.15,872.48 93.30,871.82 95.64,869.37"/>
    </edge>
    <edge id=":224_8" function="internal">
        <lane id=":224_8_0" index="0" disallow="pedestrian" speed="13.89" length="27.01" shape="87.45,868.46 90.77,875.89 92.93,881.05 94.50,886.39 96.02,894.35"/>
        <lane id=":224_8_1" index="1" disallow="pedestrian" speed="13.89" length="27.01" shape="84.52,869.74 87.75,876.95 89.85,881.97 91.38,887.15 92.86,894.88"/>
    </edge>
    <edge id=":224_10" function="internal">
        <lane id=":224_10_0" index="0" disallow="pedestrian" speed="9.47" length="5.47" shape="84.52,869.74 86.09,874.98"/>
    </edge>
    <edge id=":224_17" function="internal">
        <lane id=":224_17_0" index="0" disallow="pedestrian" speed="9.47" length="20.04" shape="86.09,874.98 86.81,877.39 86.16,883.02 82.55,886.63 76.00,888.23"/>
    </edge>
    <edge id=":224_11" function="internal">
        <lane id=":224_11_0" index="0" disallow="pedestrian" speed="6.78" length="12.43" shape="75.53,881.85 78.37,881.05 79.84,879.20 79.93,876.28 78.65,872.29"/>
    </edge>
    <edge id=":224_12" function="internal">
        <lane id=":224_12_0" index="0" disallow="pedestrian" speed="13.89" length="24.42" shape="75.53,881.85 81.13,880.75 86.36,878.30 91.19,874.51 95.64,869.37"/>
        <lane id=":224_12_1" index="1" disallow="pedestrian" speed="13.89" length="27.19" shape="75.76,885.04 82.07,883.82 87.91,881.11 93.30,876.93 98.22,871.26"/>
    </edge>
    <edge id=":224_14" function="internal">
        <lane id=":224_14_0" index="0" disallow="pedestrian" speed="10.18" length="3.23" shape="75.76,885.04 78.99,885.13"/>
    </edge>
    <edge id=":224_18" function="internal">
        <lane id=":224_18_0" index="0" disallow="pedestrian" speed="10.18" length="18.70" shape="78.99,885.13 82.56,885.23 87.67,886.94 91.10,890.15 92.86,894.88"/>
    </edge>
    <edge id=":226_0" function="internal">
        <lane id=":226_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.43" shape="211.14,569.19 204.48,572.09 200.28,574.83 196.61,578.38 191.57,583.73"/>
        <lane id=":226_0_1" index="1" disallow="pedestrian" speed="13.89" length="25.43" shape="209.99,566.21 202.95,569.26 198.49,572.13 194.61,575.87 189.27,581.50"/>
    </edge>
    <edge id=":226_2" function="internal">
        <lane id=":226_2_0" index="0" disallow="pedestrian" speed="13.89" length="6.96" shape="209.99,566.21 203.35,568.31"/>
    </edge>
    <edge id=":226_3" function="internal">
        <lane id=":226_3_0" index="0" disallow="pedestrian" speed="10.62" length="2.76" shape="209.99,566.21 207.26,566.59"/>
    </edge>
    <edge id=":226_16" function="internal">
        <lane id=":226_16_0" index="0" disallow="pedestrian" speed="13.89" length="22.15" shape="203.35,568.31 201.94,568.76 196.05,569.13 190.06,567.90 181.71,565.64"/>
    </edge>
    <edge id=":226_17" function="internal">
        <lane id=":226_17_0" index="0" disallow="pedestrian" speed="10.62" length="23.13" shape="207.26,566.59 204.63,566.96 199.80,564.87 195.50,559.92 191.72,552.13"/>
    </edge>
    <edge id=":226_4" function="internal">
        <lane id=":226_4_0" index="0" disallow="pedestrian" speed="8.38" length="15.73" shape="197.70,549.85 200.10,555.16 202.56,558.66 205.09,560.35 207.67,560.24"/>
    </edge>
    <edge id=":226_5" function="internal">
        <lane id=":226_5_0" index="0" disallow="pedestrian" speed="13.89" length="36.50" shape="197.70,549.85 200.15,559.39 199.94,568.21 197.08,576.33 191.57,583.73"/>
        <lane id=":226_5_1" index="1" disallow="pedestrian" speed="13.89" length="32.85" shape="194.71,550.99 196.93,559.60 196.76,567.56 194.21,574.86 189.27,581.50"/>
    </edge>
    <edge id=":226_7" function="internal">
        <lane id=":226_7_0" index="0" disallow="pedestrian" speed="8.77" length="25.30" shape="194.71,550.99 195.80,557.94 193.62,563.12 188.74,565.90 181.71,565.64"/>
    </edge>
    <edge id=":226_8" function="internal">
        <lane id=":226_8_0" index="0" disallow="pedestrian" speed="6.18" length="11.78" shape="183.26,559.43 186.85,559.86 188.95,558.98 189.58,556.78 188.73,553.27"/>
    </edge>
    <edge id=":226_9" function="internal">
        <lane id=":226_9_0" index="0" disallow="pedestrian" speed="13.89" length="26.14" shape="183.26,559.43 190.47,561.43 195.64,562.60 200.72,562.39 207.67,560.24"/>
        <lane id=":226_9_1" index="1" disallow="pedestrian" speed="13.89" length="26.14" shape="182.49,562.54 190.27,564.66 195.84,565.87 201.33,565.58 208.83,563.22"/>
    </edge>
    <edge id=":226_11" function="internal">
        <lane id=":226_11_0" index="0" disallow="pedestrian" speed="9.03" length="25.72" shape="182.49,562.54 189.22,565.52 192.87,570.03 193.03,575.53 189.27,581.50"/>
    </edge>
    <edge id=":226_12" function="internal">
        <lane id=":226_12_0" index="0" disallow="pedestrian" speed="6.43" length="12.33" shape="184.68,577.04 186.60,574.30 186.62,572.01 184.73,570.16 180.93,568.74"/>
    </edge>
    <edge id=":226_13" function="internal">
        <lane id=":226_13_0" index="0" disallow="pedestrian" speed="13.31" length="27.41" shape="184.68,577.04 189.57,570.90 192.38,564.70 193.09,558.44 191.72,552.13"/>
    </edge>
    <edge id=":226_14" function="internal">
        <lane id=":226_14_0" index="0" disallow="pedestrian" speed="13.89" length="28.20" shape="184.68,577.04 190.59,570.83 194.92,566.74 199.88,563.60 207.67,560.24"/>
        <lane id=":226_14_1" index="1" disallow="pedestrian" speed="13.89" length="28.20" shape="186.98,579.27 192.60,573.35 196.71,569.44 201.41,566.43 208.83,563.22"/>
    </edge>
    <edge id=":23_0" function="internal">
        <lane id=":23_0_0" index="0" disallow="pedestrian" speed="13.89" length="38.97" shape="337.06,797.11 329.50,804.29 321.17,808.14 312.07,808.68 302.21,805.89"/>
        <lane id=":23_0_1" index="1" disallow="pedestrian" speed="13.75" length="34.78" shape="334.58,795.09 327.83,801.51 320.39,804.95 312.28,805.44 303.48,802.96"/>
    </edge>
    <edge id=":23_2" function="internal">
        <lane id=":23_2_0" index="0" disallow="pedestrian" speed="8.72" length="6.92" shape="334.58,795.09 329.15,799.38"/>
    </edge>
    <edge id=":23_8" function="internal">
        <lane id=":23_8_0" index="0" disallow="pedestrian" speed="8.72" length="18.72" shape="329.15,799.38 329.01,799.49 323.32,800.07 318.45,797.06 315.36,790.68"/>
    </edge>
    <edge id=":23_3" function="internal">
        <lane id=":23_3_0" index="0" disallow="pedestrian" speed="6.19" length="12.13" shape="321.59,789.22 322.89,792.74 324.66,794.22 326.90,793.66 329.61,791.06"/>
    </edge>
    <edge id=":23_4" function="internal">
        <lane id=":23_4_0" index="0" disallow="pedestrian" speed="8.78" length="25.75" shape="318.48,789.95 318.62,797.13 315.72,802.12 310.44,804.28 303.48,802.96"/>
    </edge>
    <edge id=":23_5" function="internal">
        <lane id=":23_5_0" index="0" disallow="pedestrian" speed="6.25" length="12.26" shape="306.02,797.08 309.56,798.10 311.78,797.49 312.68,795.26 312.25,791.41"/>
    </edge>
    <edge id=":23_6" function="internal">
        <lane id=":23_6_0" index="0" disallow="pedestrian" speed="12.02" length="26.39" shape="306.02,797.08 312.68,798.95 318.83,798.57 324.48,795.94 329.61,791.06"/>
        <lane id=":23_6_1" index="1" disallow="pedestrian" speed="12.91" length="30.58" shape="304.75,800.02 312.48,802.20 319.61,801.76 326.15,798.72 332.09,793.08"/>
    </edge>
    <edge id=":247_0" function="internal">
        <lane id=":247_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.61" shape="274.26,381.47 272.16,376.96 270.16,374.16 267.65,371.71 264.00,368.22"/>
        <lane id=":247_0_1" index="1" disallow="pedestrian" speed="13.89" length="17.61" shape="277.23,380.27 274.99,375.42 272.86,372.39 270.19,369.73 266.28,365.97"/>
    </edge>
    <edge id=":247_2" function="internal">
        <lane id=":247_2_0" index="0" disallow="pedestrian" speed="12.77" length="3.11" shape="277.23,380.27 276.62,377.23"/>
    </edge>
    <edge id=":247_9" function="internal">
        <lane id=":247_9_0" index="0" disallow="pedestrian" speed="12.77" length="16.11" shape="276.62,377.23 276.52,376.71 277.02,372.50 278.73,367.66 281.64,362.18"/>
    </edge>
    <edge id=":247_3" function="internal">
        <lane id=":247_3_0" index="0" disallow="pedestrian" speed="10.69" length="13.32" shape="287.11,365.50 284.85,369.59 283.44,373.02 282.88,375.79 283.16,377.88"/>
        <lane id=":247_3_1" index="1" disallow="pedestrian" speed="11.77" length="16.26" shape="284.38,363.84 281.79,368.62 280.23,372.76 279.70,376.25 280.19,379.08"/>
    </edge>
    <edge id=":247_5" function="internal">
        <lane id=":247_5_0" index="0" disallow="pedestrian" speed="9.11" length="22.21" shape="284.38,363.84 280.37,368.72 276.01,370.70 271.31,369.79 266.28,365.97"/>
    </edge>
    <edge id=":247_6" function="internal">
        <lane id=":247_6_0" index="0" disallow="pedestrian" speed="6.28" length="9.92" shape="270.83,361.47 273.08,363.17 275.17,363.58 277.12,362.70 278.91,360.52"/>
    </edge>
    <edge id=":247_7" function="internal">
        <lane id=":247_7_0" index="0" disallow="pedestrian" speed="13.89" length="20.15" shape="270.83,361.47 275.26,365.77 278.26,368.84 280.63,372.33 283.16,377.88"/>
        <lane id=":247_7_1" index="1" disallow="pedestrian" speed="13.89" length="20.15" shape="268.55,363.72 272.72,367.75 275.56,370.62 277.81,373.87 280.19,379.08"/>
    </edge>
    <edge id=":254_0" function="internal">
        <lane id=":254_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.35" shape="689.79,772.63 687.26,772.69 685.26,773.92 683.81,776.31 682.89,779.87"/>
    </edge>
    <edge id=":254_1" function="internal">
        <lane id=":254_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.18" shape="689.79,772.63 682.60,771.49 677.59,771.29 672.57,771.82 665.32,772.88"/>
        <lane id=":254_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.18" shape="690.37,769.48 682.88,768.29 677.66,768.07 672.43,768.61 664.88,769.71"/>
    </edge>
    <edge id=":254_3" function="internal">
        <lane id=":254_3_0" index="0" disallow="pedestrian" speed="13.89" length="5.41" shape="690.37,769.48 685.19,767.94"/>
    </edge>
    <edge id=":254_4" function="internal">
        <lane id=":254_4_0" index="0" disallow="pedestrian" speed="11.17" length="2.57" shape="690.37,769.48 688.06,768.37"/>
    </edge>
    <edge id=":254_25" function="internal">
        <lane id=":254_25_0" index="0" disallow="pedestrian" speed="13.89" length="27.27" shape="685.19,767.94 681.63,766.88 676.14,762.91 671.81,757.13 666.54,749.15"/>
    </edge>
    <edge id=":254_26" function="internal">
        <lane id=":254_26_0" index="0" disallow="pedestrian" speed="11.17" length="26.48" shape="688.06,768.37 685.39,767.08 682.49,762.11 681.68,754.57 682.95,744.47"/>
    </edge>
    <edge id=":254_5" function="internal">
        <lane id=":254_5_0" index="0" disallow="pedestrian" speed="9.11" length="18.94" shape="689.23,745.75 688.12,752.98 688.14,758.30 689.28,761.71 691.54,763.19"/>
    </edge>
    <edge id=":254_6" function="internal">
        <lane id=":254_6_0" index="0" disallow="pedestrian" speed="13.89" length="34.78" shape="689.23,745.75 682.89,779.87"/>
        <lane id=":254_6_1" index="1" disallow="pedestrian" speed="13.89" length="34.78" shape="686.09,745.11 679.72,779.37"/>
    </edge>
    <edge id=":254_8" function="internal">
        <lane id=":254_8_0" index="0" disallow="pedestrian" speed="13.89" length="6.25" shape="686.09,745.11 684.26,751.08"/>
    </edge>
    <edge id=":254_9" function="internal">
        <lane id=":254_9_0" index="0" disallow="pedestrian" speed="8.62" length="2.83" shape="686.09,745.11 684.87,747.66"/>
    </edge>
    <edge id=":254_27" function="internal">
        <lane id=":254_27_0" index="0" disallow="pedestrian" speed="13.89" length="28.53" shape="684.26,751.08 683.06,755.00 678.52,762.40 672.46,767.31 664.88,769.71"/>
    </edge>
    <edge id=":254_28" function="internal">
        <lane id=":254_28_0" index="0" disallow="pedestrian" speed="8.62" length="23.46" shape="684.87,747.66 682.99,751.60 677.86,754.61 671.96,753.88 666.54,749.15"/>
    </edge>
    <edge id=":254_10" function="internal">
        <lane id=":254_10_0" index="0" disallow="pedestrian" speed="6.24" length="13.01" shape="671.79,745.49 674.53,748.59 676.77,749.34 678.54,747.76 679.82,743.83"/>
    </edge>
    <edge id=":254_11" function="internal">
        <lane id=":254_11_0" index="0" disallow="pedestrian" speed="13.89" length="27.77" shape="671.79,745.49 676.24,752.51 679.62,757.51 684.02,760.93 691.54,763.19"/>
    </edge>
    <edge id=":254_12" function="internal">
        <lane id=":254_12_0" index="0" disallow="pedestrian" speed="13.89" length="36.12" shape="671.79,745.49 677.47,753.97 681.43,761.74 683.34,769.98 682.89,779.87"/>
        <lane id=":254_12_1" index="1" disallow="pedestrian" speed="13.89" length="36.12" shape="669.17,747.32 674.76,755.44 678.53,762.41 680.26,769.84 679.72,779.37"/>
    </edge>
    <edge id=":254_14" function="internal">
        <lane id=":254_14_0" index="0" disallow="pedestrian" speed="9.68" length="28.89" shape="669.17,747.32 673.32,754.96 674.45,761.76 671.86,766.94 664.88,769.71"/>
    </edge>
    <edge id=":254_15" function="internal">
        <lane id=":254_15_0" index="0" disallow="pedestrian" speed="7.23" length="15.48" shape="664.00,763.37 666.92,762.19 667.88,759.73 666.88,755.99 663.92,750.98"/>
    </edge>
    <edge id=":254_16" function="internal">
        <lane id=":254_16_0" index="0" disallow="pedestrian" speed="12.52" length="26.86" shape="664.00,763.37 669.56,761.52 674.05,757.64 677.47,751.75 679.82,743.83"/>
    </edge>
    <edge id=":254_17" function="internal">
        <lane id=":254_17_0" index="0" disallow="pedestrian" speed="13.89" length="27.24" shape="664.00,763.37 672.16,762.19 677.81,761.63 683.45,761.89 691.54,763.19"/>
        <lane id=":254_17_1" index="1" disallow="pedestrian" speed="13.89" length="27.24" shape="664.44,766.54 672.29,765.40 677.74,764.85 683.16,765.09 690.96,766.34"/>
    </edge>
    <edge id=":254_19" function="internal">
        <lane id=":254_19_0" index="0" disallow="pedestrian" speed="9.43" length="5.48" shape="664.44,766.54 669.93,766.46"/>
    </edge>
    <edge id=":254_29" function="internal">
        <lane id=":254_29_0" index="0" disallow="pedestrian" speed="9.43" length="19.15" shape="669.93,766.46 672.03,766.43 677.10,768.52 679.67,772.84 679.72,779.37"/>
    </edge>
    <edge id=":254_20" function="internal">
        <lane id=":254_20_0" index="0" disallow="pedestrian" speed="6.74" length="11.95" shape="673.40,778.38 673.30,775.50 671.91,773.62 669.26,772.75 665.32,772.88"/>
    </edge>
    <edge id=":254_21" function="internal">
        <lane id=":254_21_0" index="0" disallow="pedestrian" speed="13.89" length="30.28" shape="673.40,778.38 674.03,769.73 672.61,763.77 669.21,758.26 663.92,750.98"/>
    </edge>
    <edge id=":254_22" function="internal">
        <lane id=":254_22_0" index="0" disallow="pedestrian" speed="13.89" length="35.07" shape="673.40,778.38 679.82,743.83"/>
        <lane id=":254_22_1" index="1" disallow="pedestrian" speed="13.89" length="35.07" shape="676.56,778.88 682.95,744.47"/>
    </edge>
    <edge id=":254_24" function="internal">
        <lane id=":254_24_0" index="0" disallow="pedestrian" speed="9.71" length="6.72" shape="676.56,778.88 678.33,772.55 678.42,772.43"/>
    </edge>
    <edge id=":254_30" function="internal">
        <lane id=":254_30_0" index="0" disallow="pedestrian" speed="9.71" length="15.12" shape="678.42,772.43 681.32,768.35 685.53,766.28 690.96,766.34"/>
    </edge>
    <edge id=":256_0" function="internal">
        <lane id=":256_0_0" index="0" disallow="pedestrian" speed="6.18" length="10.95" shape="633.03,706.64 630.83,704.24 628.73,703.53 626.72,704.49 624.82,707.12"/>
    </edge>
    <edge id=":256_1" function="internal">
        <lane id=":256_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.31" shape="633.03,706.64 613.42,679.80"/>
        <lane id=":256_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.31" shape="635.66,704.81 615.96,677.86"/>
    </edge>
    <edge id=":256_3" function="internal">
        <lane id=":256_3_0" index="0" disallow="pedestrian" speed="13.89" length="5.07" shape="635.66,704.81 633.27,700.34"/>
    </edge>
    <edge id=":256_16" function="internal">
        <lane id=":256_16_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" shape="633.27,700.34 631.90,697.78 630.07,690.25 630.18,682.22 632.21,673.69"/>
    </edge>
    <edge id=":256_4" function="internal">
        <lane id=":256_4_0" index="0" disallow="pedestrian" speed="13.89" length="26.51" shape="638.27,675.76 636.58,682.78 636.45,689.35 637.90,695.48 640.91,701.15"/>
    </edge>
    <edge id=":256_5" function="internal">
        <lane id=":256_5_0" index="0" disallow="pedestrian" speed="13.89" length="33.92" shape="638.27,675.76 635.11,684.79 632.38,691.80 629.22,698.64 624.82,707.12"/>
        <lane id=":256_5_1" index="1" disallow="pedestrian" speed="13.89" length="33.92" shape="635.24,674.73 632.12,683.68 629.45,690.53 626.37,697.20 622.00,705.61"/>
    </edge>
    <edge id=":256_7" function="internal">
        <lane id=":256_7_0" index="0" disallow="pedestrian" speed="8.79" length="3.63" shape="635.24,674.73 633.39,677.85"/>
    </edge>
    <edge id=":256_17" function="internal">
        <lane id=":256_17_0" index="0" disallow="pedestrian" speed="8.79" length="21.54" shape="633.39,677.85 631.67,680.76 626.75,683.38 621.26,682.45 615.96,677.86"/>
    </edge>
    <edge id=":256_8" function="internal">
        <lane id=":256_8_0" index="0" disallow="pedestrian" speed="6.18" length="11.65" shape="621.05,673.98 623.55,676.51 625.74,677.13 627.61,675.85 629.18,672.66"/>
    </edge>
    <edge id=":256_9" function="internal">
        <lane id=":256_9_0" index="0" disallow="pedestrian" speed="13.89" length="33.58" shape="621.05,673.98 640.91,701.15"/>
        <lane id=":256_9_1" index="1" disallow="pedestrian" speed="13.89" length="33.58" shape="618.51,675.92 638.28,702.98"/>
    </edge>
    <edge id=":256_11" function="internal">
        <lane id=":256_11_0" index="0" disallow="pedestrian" speed="13.89" length="7.86" shape="618.51,675.92 622.56,682.66"/>
    </edge>
    <edge id=":256_18" function="internal">
        <lane id=":256_18_0" index="0" disallow="pedestrian" speed="13.89" length="23.86" shape="622.56,682.66 622.99,683.37 625.07,690.81 624.74,698.22 622.00,705.61"/>
    </edge>
    <edge id=":256_12" function="internal">
        <lane id=":256_12_0" index="0" disallow="pedestrian" speed="12.52" length="24.38" shape="616.35,702.60 618.40,697.00 618.59,691.33 616.93,685.60 613.42,679.80"/>
    </edge>
    <edge id=":256_13" function="internal">
        <lane id=":256_13_0" index="0" disallow="pedestrian" speed="13.89" length="32.89" shape="616.35,702.60 620.66,694.34 623.60,687.99 626.13,681.47 629.18,672.66"/>
        <lane id=":256_13_1" index="1" disallow="pedestrian" speed="13.89" length="32.89" shape="619.17,704.11 623.51,695.77 626.52,689.26 629.12,682.57 632.21,673.69"/>
    </edge>
    <edge id=":256_15" function="internal">
        <lane id=":256_15_0" index="0" disallow="pedestrian" speed="9.11" length="4.85" shape="619.17,704.11 622.01,700.18"/>
    </edge>
    <edge id=":256_19" function="internal">
        <lane id=":256_19_0" index="0" disallow="pedestrian" speed="9.11" length="20.62" shape="622.01,700.18 623.61,697.97 628.27,695.74 633.16,697.41 638.28,702.98"/>
    </edge>
    <edge id=":260_0" function="internal">
        <lane id=":260_0_0" index="0" disallow="pedestrian" speed="6.21" length="12.51" shape="473.28,915.40 472.21,911.63 470.54,910.00 468.26,910.51 465.38,913.16"/>
    </edge>
    <edge id=":260_1" function="internal">
        <lane id=":260_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.84" shape="473.28,915.40 469.30,887.78"/>
        <lane id=":260_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.84" shape="476.44,914.90 472.48,887.43"/>
    </edge>
    <edge id=":260_3" function="internal">
        <lane id=":260_3_0" index="0" disallow="pedestrian" speed="9.52" length="6.46" shape="476.44,914.90 476.22,908.45"/>
    </edge>
    <edge id=":260_14" function="internal">
        <lane id=":260_14_0" index="0" disallow="pedestrian" speed="9.52" length="21.28" shape="476.22,908.45 476.16,906.65 478.26,900.49 482.89,897.28 490.21,897.85"/>
    </edge>
    <edge id=":260_4" function="internal">
        <lane id=":260_4_0" index="0" disallow="pedestrian" speed="7.01" length="14.41" shape="488.28,903.95 485.14,903.69 483.17,905.27 482.38,908.67 482.76,913.91"/>
    </edge>
    <edge id=":260_5" function="internal">
        <lane id=":260_5_0" index="0" disallow="pedestrian" speed="13.21" length="28.02" shape="488.28,903.95 481.02,902.61 474.38,903.35 468.35,906.17 462.95,911.08"/>
    </edge>
    <edge id=":260_6" function="internal">
        <lane id=":260_6_0" index="0" disallow="pedestrian" speed="11.98" length="3.12" shape="489.24,900.90 486.33,899.77"/>
    </edge>
    <edge id=":260_15" function="internal">
        <lane id=":260_15_0" index="0" disallow="pedestrian" speed="11.98" length="19.49" shape="486.33,899.77 482.25,898.19 477.13,895.03 473.87,891.45 472.48,887.43"/>
    </edge>
    <edge id=":260_7" function="internal">
        <lane id=":260_7_0" index="0" disallow="pedestrian" speed="9.92" length="15.30" shape="478.84,886.73 479.79,888.86 482.16,890.91 485.95,892.89 491.17,894.80"/>
    </edge>
    <edge id=":260_8" function="internal">
        <lane id=":260_8_0" index="0" disallow="pedestrian" speed="13.89" length="27.53" shape="478.84,886.73 482.76,913.91"/>
        <lane id=":260_8_1" index="1" disallow="pedestrian" speed="13.89" length="27.53" shape="475.66,887.08 479.60,914.41"/>
    </edge>
    <edge id=":260_10" function="internal">
        <lane id=":260_10_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="475.66,887.08 475.36,890.06"/>
    </edge>
    <edge id=":260_16" function="internal">
        <lane id=":260_16_0" index="0" disallow="pedestrian" speed="13.89" length="24.71" shape="475.36,890.06 475.20,891.63 472.92,897.14 468.84,903.63 462.95,911.08"/>
    </edge>
    <edge id=":260_11" function="internal">
        <lane id=":260_11_0" index="0" disallow="pedestrian" speed="13.89" length="22.54" shape="458.09,906.92 463.21,900.56 466.79,895.25 468.82,890.99 469.30,887.78"/>
    </edge>
    <edge id=":260_12" function="internal">
        <lane id=":260_12_0" index="0" disallow="pedestrian" speed="13.89" length="33.71" shape="460.52,909.00 467.56,902.25 474.86,898.14 482.41,896.67 490.21,897.85"/>
    </edge>
    <edge id=":260_13" function="internal">
        <lane id=":260_13_0" index="0" disallow="pedestrian" speed="8.67" length="6.44" shape="460.52,909.00 465.72,905.20"/>
    </edge>
    <edge id=":260_17" function="internal">
        <lane id=":260_17_0" index="0" disallow="pedestrian" speed="8.67" length="19.51" shape="465.72,905.20 466.28,904.78 472.11,904.48 476.91,907.79 479.60,914.41"/>
    </edge>
    <edge id=":264_0" function="internal">
        <lane id=":264_0_0" index="0" disallow="pedestrian" speed="5.56" length="3.74" shape="324.75,306.87 323.78,306.97 322.94,307.30 322.22,307.84 321.63,308.61"/>
        <lane id=":264_0_1" index="1" disallow="pedestrian" speed="7.39" length="7.07" shape="324.78,303.67 322.96,303.86 321.37,304.47 320.02,305.50 318.89,306.95"/>
    </edge>
    <edge id=":264_2" function="internal">
        <lane id=":264_2_0" index="0" disallow="pedestrian" speed="10.09" length="13.72" shape="313.42,303.63 315.60,300.82 318.23,298.82 321.32,297.64 324.86,297.27"/>
        <lane id=":264_2_1" index="1" disallow="pedestrian" speed="8.84" length="10.39" shape="316.16,305.29 317.81,303.16 319.80,301.65 322.14,300.75 324.82,300.47"/>
    </edge>
    <edge id=":266_0" function="internal">
        <lane id=":266_0_0" index="0" disallow="pedestrian" speed="6.24" length="13.00" shape="656.08,381.14 654.94,377.17 653.24,375.52 650.96,376.19 648.12,379.19"/>
    </edge>
    <edge id=":266_1" function="internal">
        <lane id=":266_1_0" index="0" disallow="pedestrian" speed="13.58" length="26.80" shape="656.08,381.14 654.10,372.84 651.23,366.43 647.48,361.89 642.83,359.23"/>
        <lane id=":266_1_1" index="1" disallow="pedestrian" speed="13.89" length="30.26" shape="659.24,380.62 657.01,371.45 653.70,364.33 649.31,359.24 643.85,356.20"/>
    </edge>
    <edge id=":266_3" function="internal">
        <lane id=":266_3_0" index="0" disallow="pedestrian" speed="13.89" length="37.17" shape="645.90,350.14 652.99,353.95 658.63,360.13 662.82,368.67 665.55,379.57"/>
        <lane id=":266_3_1" index="1" disallow="pedestrian" speed="13.89" length="33.71" shape="644.87,353.17 651.15,356.60 656.17,362.23 659.91,370.06 662.39,380.09"/>
    </edge>
    <edge id=":266_5" function="internal">
        <lane id=":266_5_0" index="0" disallow="pedestrian" speed="10.25" length="8.11" shape="644.87,353.17 651.39,357.21 651.51,357.63"/>
    </edge>
    <edge id=":266_9" function="internal">
        <lane id=":266_9_0" index="0" disallow="pedestrian" speed="10.25" length="21.72" shape="651.51,357.63 652.93,362.79 650.61,369.58 645.56,377.27"/>
    </edge>
    <edge id=":266_6" function="internal">
        <lane id=":266_6_0" index="0" disallow="pedestrian" speed="7.80" length="16.73" shape="640.45,373.42 643.97,368.05 645.54,363.89 645.16,360.96 642.83,359.23"/>
        <lane id=":266_6_1" index="1" disallow="pedestrian" speed="9.06" length="23.02" shape="643.01,375.34 647.43,368.33 649.05,362.81 647.85,358.76 643.85,356.20"/>
    </edge>
    <edge id=":266_8" function="internal">
        <lane id=":266_8_0" index="0" disallow="pedestrian" speed="8.62" length="26.29" shape="643.01,375.34 648.59,370.81 654.52,370.29 659.54,373.49 662.39,380.09"/>
    </edge>
    <edge id=":280_0" function="internal">
        <lane id=":280_0_0" index="0" disallow="pedestrian" speed="6.51" length="7.44" shape="451.75,150.31 451.03,148.46 449.89,147.15 448.34,146.37 446.37,146.11"/>
    </edge>
    <edge id=":280_1" function="internal">
        <lane id=":280_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.73" shape="451.75,150.31 450.57,145.18 450.25,141.48 451.02,137.90 453.12,133.13"/>
        <lane id=":280_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.73" shape="454.86,149.56 453.82,145.07 453.52,141.84 454.17,138.71 456.00,134.53"/>
    </edge>
    <edge id=":280_3" function="internal">
        <lane id=":280_3_0" index="0" disallow="pedestrian" speed="12.08" length="12.23" shape="461.75,137.34 460.47,140.31 460.06,142.55 460.32,144.85 461.08,148.04"/>
        <lane id=":280_3_1" index="1" disallow="pedestrian" speed="13.22" length="12.23" shape="458.87,135.94 457.32,139.51 456.79,142.19 457.07,144.96 457.97,148.80"/>
    </edge>
    <edge id=":280_5" function="internal">
        <lane id=":280_5_0" index="0" disallow="pedestrian" speed="10.13" length="3.66" shape="458.87,135.94 456.82,138.97"/>
    </edge>
    <edge id=":280_9" function="internal">
        <lane id=":280_9_0" index="0" disallow="pedestrian" speed="10.13" length="11.48" shape="456.82,138.97 454.05,141.14 450.56,142.46 446.35,142.91"/>
    </edge>
    <edge id=":280_6" function="internal">
        <lane id=":280_6_0" index="0" disallow="pedestrian" speed="7.51" length="8.02" shape="446.31,136.51 448.68,136.29 450.60,135.65 452.08,134.60 453.12,133.13"/>
        <lane id=":280_6_1" index="1" disallow="pedestrian" speed="8.92" length="11.58" shape="446.33,139.71 449.62,139.37 452.33,138.40 454.45,136.78 456.00,134.53"/>
    </edge>
    <edge id=":280_8" function="internal">
        <lane id=":280_8_0" index="0" disallow="pedestrian" speed="9.31" length="16.11" shape="446.33,139.71 450.59,140.26 453.95,141.95 456.41,144.80 457.97,148.80"/>
    </edge>
    <edge id=":37_0" function="internal">
        <lane id=":37_0_0" index="0" disallow="pedestrian" speed="8.73" length="14.18" shape="200.16,761.65 195.42,759.92 191.62,759.24 188.77,759.62 186.86,761.06"/>
    </edge>
    <edge id=":37_1" function="internal">
        <lane id=":37_1_0" index="0" disallow="pedestrian" speed="13.89" length="29.56" shape="200.16,761.65 191.91,757.94 186.52,754.54 182.41,749.77 178.01,741.96"/>
        <lane id=":37_1_1" index="1" disallow="pedestrian" speed="13.89" length="29.56" shape="201.43,758.71 193.78,755.28 188.77,752.15 184.94,747.74 180.86,740.51"/>
    </edge>
    <edge id=":37_3" function="internal">
        <lane id=":37_3_0" index="0" disallow="pedestrian" speed="9.10" length="5.64" shape="201.43,758.71 196.62,755.79"/>
    </edge>
    <edge id=":37_16" function="internal">
        <lane id=":37_16_0" index="0" disallow="pedestrian" speed="9.10" length="19.27" shape="196.62,755.79 195.15,754.90 192.56,750.49 193.66,745.51 198.44,739.93"/>
    </edge>
    <edge id=":37_4" function="internal">
        <lane id=":37_4_0" index="0" disallow="pedestrian" speed="6.19" length="10.77" shape="202.69,744.72 200.62,747.13 200.14,749.29 201.27,751.19 203.98,752.84"/>
    </edge>
    <edge id=":37_5" function="internal">
        <lane id=":37_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.18" shape="202.69,744.72 197.57,749.16 194.10,752.28 190.97,755.70 186.86,761.06"/>
        <lane id=":37_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.18" shape="200.57,742.32 195.29,746.90 191.73,750.12 188.51,753.64 184.28,759.17"/>
    </edge>
    <edge id=":37_7" function="internal">
        <lane id=":37_7_0" index="0" disallow="pedestrian" speed="9.45" length="6.23" shape="200.57,742.32 195.43,745.85"/>
    </edge>
    <edge id=":37_17" function="internal">
        <lane id=":37_17_0" index="0" disallow="pedestrian" speed="9.45" length="17.86" shape="195.43,745.85 194.49,746.50 189.18,747.59 184.64,745.59 180.86,740.51"/>
    </edge>
    <edge id=":37_8" function="internal">
        <lane id=":37_8_0" index="0" disallow="pedestrian" speed="6.78" length="11.78" shape="186.56,737.59 188.30,739.80 190.51,740.53 193.18,739.78 196.32,737.53"/>
    </edge>
    <edge id=":37_9" function="internal">
        <lane id=":37_9_0" index="0" disallow="pedestrian" speed="13.89" length="25.09" shape="186.56,737.59 190.01,743.67 193.26,747.35 197.52,749.96 203.98,752.84"/>
        <lane id=":37_9_1" index="1" disallow="pedestrian" speed="13.89" length="25.09" shape="183.71,739.05 187.48,745.71 191.01,749.75 195.65,752.62 202.71,755.78"/>
    </edge>
    <edge id=":37_11" function="internal">
        <lane id=":37_11_0" index="0" disallow="pedestrian" speed="11.95" length="5.60" shape="183.71,739.05 185.82,744.23"/>
    </edge>
    <edge id=":37_18" function="internal">
        <lane id=":37_18_0" index="0" disallow="pedestrian" speed="11.95" length="15.61" shape="185.82,744.23 186.10,744.92 187.00,750.23 186.39,754.98 184.28,759.17"/>
    </edge>
    <edge id=":37_12" function="internal">
        <lane id=":37_12_0" index="0" disallow="pedestrian" speed="9.83" length="14.14" shape="179.11,755.39 180.32,752.81 180.53,749.71 179.77,746.10 178.01,741.96"/>
    </edge>
    <edge id=":37_13" function="internal">
        <lane id=":37_13_0" index="0" disallow="pedestrian" speed="13.89" length="24.55" shape="179.11,755.39 183.59,749.54 186.98,745.79 190.75,742.38 196.32,737.53"/>
        <lane id=":37_13_1" index="1" disallow="pedestrian" speed="13.89" length="24.55" shape="181.69,757.28 186.05,751.59 189.36,747.95 193.02,744.64 198.44,739.93"/>
    </edge>
    <edge id=":37_15" function="internal">
        <lane id=":37_15_0" index="0" disallow="pedestrian" speed="10.94" length="3.72" shape="181.69,757.28 184.48,754.82"/>
    </edge>
    <edge id=":37_19" function="internal">
        <lane id=":37_19_0" index="0" disallow="pedestrian" speed="10.94" length="19.06" shape="184.48,754.82 185.22,754.17 189.90,752.88 195.73,753.41 202.71,755.78"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="6.84" length="13.90" shape="286.20,680.21 284.85,677.28 282.61,676.31 279.49,677.29 275.50,680.24"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="pedestrian" speed="12.63" length="26.14" shape="286.20,680.21 283.89,674.58 279.89,670.20 274.20,667.06 266.82,665.17"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" disallow="pedestrian" speed="13.89" length="37.08" shape="286.20,680.21 283.63,670.61 280.78,662.74 277.26,655.12 272.65,646.28"/>
        <lane id=":4_2_1" index="1" disallow="pedestrian" speed="13.89" length="37.08" shape="289.32,679.48 286.70,669.76 283.75,661.62 280.13,653.74 275.48,644.78"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" disallow="pedestrian" speed="13.89" length="6.73" shape="289.32,679.48 288.25,672.83"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" disallow="pedestrian" speed="12.65" length="3.60" shape="289.32,679.48 289.09,675.88"/>
    </edge>
    <edge id=":4_36" function="internal">
        <lane id=":4_36_0" index="0" disallow="pedestrian" speed="13.89" length="31.43" shape="288.25,672.83 287.71,669.47 287.84,660.63 289.47,651.84 292.34,642.01"/>
    </edge>
    <edge id=":4_37" function="internal">
        <lane id=":4_37_0" index="0" disallow="pedestrian" speed="12.65" length="28.99" shape="289.09,675.88 288.81,671.54 291.26,664.73 296.68,659.04 305.06,654.46"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" disallow="pedestrian" speed="10.78" length="23.43" shape="307.47,660.39 301.23,663.73 297.16,667.78 295.27,672.54 295.55,678.02"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" disallow="pedestrian" speed="13.89" length="38.40" shape="307.47,660.39 298.19,664.48 290.49,668.71 283.28,673.74 275.50,680.24"/>
        <lane id=":4_7_1" index="1" disallow="pedestrian" speed="13.89" length="38.40" shape="306.26,657.42 296.84,661.60 288.82,666.03 281.30,671.26 273.38,677.85"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" disallow="pedestrian" speed="13.89" length="39.78" shape="306.26,657.42 296.40,660.85 287.13,662.70 277.69,663.05 267.30,662.01"/>
    </edge>
    <edge id=":4_10" function="internal">
        <lane id=":4_10_0" index="0" disallow="pedestrian" speed="13.17" length="6.67" shape="306.26,657.42 299.77,658.97"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" disallow="pedestrian" speed="8.88" length="3.52" shape="306.26,657.42 302.78,657.90"/>
    </edge>
    <edge id=":4_38" function="internal">
        <lane id=":4_38_0" index="0" disallow="pedestrian" speed="13.17" length="30.47" shape="299.77,658.97 296.92,659.66 288.67,658.29 281.53,653.34 275.48,644.78"/>
    </edge>
    <edge id=":4_39" function="internal">
        <lane id=":4_39_0" index="0" disallow="pedestrian" speed="8.88" length="23.61" shape="302.78,657.90 299.09,658.40 293.98,655.47 291.54,649.67 292.34,642.01"/>
    </edge>
    <edge id=":4_12" function="internal">
        <lane id=":4_12_0" index="0" disallow="pedestrian" speed="6.50" length="13.80" shape="298.44,643.94 297.44,648.62 298.01,651.43 300.15,652.39 303.85,651.50"/>
    </edge>
    <edge id=":4_13" function="internal">
        <lane id=":4_13_0" index="0" disallow="pedestrian" speed="13.89" length="34.80" shape="298.44,643.94 295.59,653.25 294.01,660.87 293.92,668.54 295.55,678.02"/>
        <lane id=":4_13_1" index="1" disallow="pedestrian" speed="13.89" length="36.48" shape="295.39,642.98 292.53,652.54 290.93,660.75 290.81,669.01 292.43,678.75"/>
    </edge>
    <edge id=":4_15" function="internal">
        <lane id=":4_15_0" index="0" disallow="pedestrian" speed="13.89" length="41.77" shape="295.39,642.98 291.61,653.06 286.89,662.04 280.91,670.21 273.38,677.85"/>
    </edge>
    <edge id=":4_16" function="internal">
        <lane id=":4_16_0" index="0" disallow="pedestrian" speed="13.53" length="11.60" shape="295.39,642.98 290.98,652.52 290.22,653.30"/>
    </edge>
    <edge id=":4_17" function="internal">
        <lane id=":4_17_0" index="0" disallow="pedestrian" speed="8.60" length="4.41" shape="295.39,642.98 293.06,646.73"/>
    </edge>
    <edge id=":4_40" function="internal">
        <lane id=":4_40_0" index="0" disallow="pedestrian" speed="13.53" length="25.89" shape="290.22,653.30 284.83,658.87 276.94,662.04 267.30,662.01"/>
    </edge>
    <edge id=":4_41" function="internal">
        <lane id=":4_41_0" index="0" disallow="pedestrian" speed="8.60" length="21.96" shape="293.06,646.73 291.59,649.10 286.13,651.53 280.32,650.13 275.48,644.78"/>
    </edge>
    <edge id=":4_18" function="internal">
        <lane id=":4_18_0" index="0" disallow="pedestrian" speed="6.25" length="13.14" shape="281.13,641.78 283.50,645.23 285.65,646.26 287.58,644.87 289.29,641.04"/>
    </edge>
    <edge id=":4_19" function="internal">
        <lane id=":4_19_0" index="0" disallow="pedestrian" speed="11.40" length="27.56" shape="281.13,641.78 285.66,648.24 290.95,652.01 297.02,653.09 303.85,651.50"/>
    </edge>
    <edge id=":4_20" function="internal">
        <lane id=":4_20_0" index="0" disallow="pedestrian" speed="13.89" length="38.72" shape="281.13,641.78 285.87,650.98 289.70,659.39 292.84,668.06 295.55,678.02"/>
        <lane id=":4_20_1" index="1" disallow="pedestrian" speed="13.89" length="38.72" shape="278.31,643.28 283.00,652.36 286.73,660.51 289.77,668.91 292.43,678.75"/>
    </edge>
    <edge id=":4_22" function="internal">
        <lane id=":4_22_0" index="0" disallow="pedestrian" speed="13.89" length="6.28" shape="278.31,643.28 280.55,649.14"/>
    </edge>
    <edge id=":4_23" function="internal">
        <lane id=":4_23_0" index="0" disallow="pedestrian" speed="9.16" length="3.94" shape="278.31,643.28 279.46,647.05"/>
    </edge>
    <edge id=":4_42" function="internal">
        <lane id=":4_42_0" index="0" disallow="pedestrian" speed="13.89" length="31.78" shape="280.55,649.14 282.09,653.14 282.53,662.19 279.62,670.43 273.38,677.85"/>
    </edge>
    <edge id=":4_43" function="internal">
        <lane id=":4_43_0" index="0" disallow="pedestrian" speed="9.16" length="24.23" shape="279.46,647.05 280.65,650.96 279.40,657.33 274.85,661.36 267.30,662.01"/>
    </edge>
    <edge id=":4_24" function="internal">
        <lane id=":4_24_0" index="0" disallow="pedestrian" speed="6.82" length="14.93" shape="268.28,655.68 272.38,655.69 274.47,654.12 274.57,650.99 272.65,646.28"/>
    </edge>
    <edge id=":4_25" function="internal">
        <lane id=":4_25_0" index="0" disallow="pedestrian" speed="11.80" length="28.29" shape="268.28,655.68 275.44,655.67 281.33,653.23 285.95,648.35 289.29,641.04"/>
    </edge>
    <edge id=":4_26" function="internal">
        <lane id=":4_26_0" index="0" disallow="pedestrian" speed="13.89" length="37.24" shape="268.28,655.68 278.14,656.79 286.41,656.57 294.51,654.86 303.85,651.50"/>
        <lane id=":4_26_1" index="1" disallow="pedestrian" speed="13.89" length="37.24" shape="267.79,658.85 277.91,659.92 286.77,659.63 295.46,657.85 305.06,654.46"/>
    </edge>
    <edge id=":4_28" function="internal">
        <lane id=":4_28_0" index="0" disallow="pedestrian" speed="13.89" length="4.54" shape="267.79,658.85 272.18,660.00"/>
    </edge>
    <edge id=":4_29" function="internal">
        <lane id=":4_29_0" index="0" disallow="pedestrian" speed="8.69" length="2.64" shape="267.79,658.85 270.24,659.83"/>
    </edge>
    <edge id=":4_44" function="internal">
        <lane id=":4_44_0" index="0" disallow="pedestrian" speed="13.89" length="29.23" shape="272.18,660.00 277.10,661.29 284.32,665.42 289.43,671.24 292.43,678.75"/>
    </edge>
    <edge id=":4_45" function="internal">
        <lane id=":4_45_0" index="0" disallow="pedestrian" speed="8.69" length="23.22" shape="270.24,659.83 274.41,661.50 277.75,666.24 277.51,672.04 273.38,677.85"/>
    </edge>
    <edge id=":4_30" function="internal">
        <lane id=":4_30_0" index="0" disallow="pedestrian" speed="6.20" length="12.40" shape="269.13,673.06 271.70,670.16 272.17,667.88 270.54,666.22 266.82,665.17"/>
    </edge>
    <edge id=":4_31" function="internal">
        <lane id=":4_31_0" index="0" disallow="pedestrian" speed="12.46" length="29.42" shape="269.13,673.06 273.88,667.38 276.05,661.02 275.64,653.99 272.65,646.28"/>
    </edge>
    <edge id=":4_32" function="internal">
        <lane id=":4_32_0" index="0" disallow="pedestrian" speed="13.89" length="39.33" shape="269.13,673.06 276.86,666.02 283.25,659.16 288.38,651.49 292.34,642.01"/>
    </edge>
    <edge id=":4_33" function="internal">
        <lane id=":4_33_0" index="0" disallow="pedestrian" speed="13.89" length="40.54" shape="269.13,673.06 277.34,666.29 285.49,660.67 294.14,655.85 303.85,651.50"/>
        <lane id=":4_33_1" index="1" disallow="pedestrian" speed="13.89" length="40.54" shape="271.25,675.45 279.32,668.77 287.16,663.35 295.49,658.73 305.06,654.46"/>
    </edge>
    <edge id=":4_35" function="internal">
        <lane id=":4_35_0" index="0" disallow="pedestrian" speed="9.35" length="3.50" shape="271.25,675.45 274.17,673.52"/>
    </edge>
    <edge id=":4_46" function="internal">
        <lane id=":4_46_0" index="0" disallow="pedestrian" speed="9.35" length="23.76" shape="274.17,673.52 277.94,671.01 284.17,669.79 289.23,672.23 292.43,678.75"/>
    </edge>
    <edge id=":552_0" function="internal">
        <lane id=":552_0_0" index="0" disallow="pedestrian" speed="12.66" length="5.77" shape="689.15,521.94 689.44,523.85 689.47,525.20 689.22,526.52 688.62,528.36"/>
        <lane id=":552_0_1" index="1" disallow="pedestrian" speed="11.07" length="5.77" shape="685.99,522.46 686.21,523.91 686.24,524.93 686.04,525.93 685.59,527.33"/>
    </edge>
    <edge id=":552_2" function="internal">
        <lane id=":552_2_0" index="0" disallow="pedestrian" speed="6.85" length="2.59" shape="679.53,525.26 679.70,524.76 679.77,524.40 679.76,524.03 679.68,523.51"/>
        <lane id=":552_2_1" index="1" disallow="pedestrian" speed="9.20" length="2.59" shape="682.56,526.29 682.87,525.34 683.00,524.66 682.98,523.97 682.84,522.98"/>
    </edge>
    <edge id=":79_0" function="internal">
        <lane id=":79_0_0" index="0" disallow="pedestrian" speed="9.25" length="16.93" shape="135.01,657.96 131.85,652.47 128.90,648.76 126.17,646.85 123.65,646.73"/>
    </edge>
    <edge id=":79_1" function="internal">
        <lane id=":79_1_0" index="0" disallow="pedestrian" speed="13.89" length="38.11" shape="135.01,657.96 131.59,648.47 131.31,639.46 134.17,630.94 140.16,622.91"/>
        <lane id=":79_1_1" index="1" disallow="pedestrian" speed="13.89" length="34.10" shape="137.86,656.50 134.80,648.01 134.55,639.94 137.10,632.32 142.46,625.14"/>
    </edge>
    <edge id=":79_3" function="internal">
        <lane id=":79_3_0" index="0" disallow="pedestrian" speed="8.75" length="25.41" shape="137.86,656.50 136.04,649.69 137.70,644.28 142.31,641.01 149.35,640.59"/>
    </edge>
    <edge id=":79_4" function="internal">
        <lane id=":79_4_0" index="0" disallow="pedestrian" speed="6.18" length="11.89" shape="148.37,646.91 144.72,646.81 142.70,647.89 142.31,650.15 143.56,653.59"/>
    </edge>
    <edge id=":79_5" function="internal">
        <lane id=":79_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.90" shape="148.37,646.91 141.01,645.56 135.84,644.70 130.76,644.90 123.65,646.73"/>
        <lane id=":79_5_1" index="1" disallow="pedestrian" speed="13.89" length="25.90" shape="148.86,643.75 141.06,642.33 135.59,641.46 130.20,641.72 122.67,643.69"/>
    </edge>
    <edge id=":79_7" function="internal">
        <lane id=":79_7_0" index="0" disallow="pedestrian" speed="8.78" length="3.90" shape="148.86,643.75 145.21,642.37"/>
    </edge>
    <edge id=":79_16" function="internal">
        <lane id=":79_16_0" index="0" disallow="pedestrian" speed="8.78" length="21.56" shape="145.21,642.37 142.23,641.24 138.75,636.76 138.72,631.12 142.46,625.14"/>
    </edge>
    <edge id=":79_8" function="internal">
        <lane id=":79_8_0" index="0" disallow="pedestrian" speed="6.21" length="11.95" shape="147.05,629.59 144.88,632.50 144.62,634.77 146.27,636.41 149.84,637.43"/>
    </edge>
    <edge id=":79_9" function="internal">
        <lane id=":79_9_0" index="0" disallow="pedestrian" speed="12.73" length="28.14" shape="147.05,629.59 141.90,636.08 139.12,642.49 138.73,648.81 140.71,655.05"/>
    </edge>
    <edge id=":79_10" function="internal">
        <lane id=":79_10_0" index="0" disallow="pedestrian" speed="13.89" length="28.77" shape="147.05,629.59 141.07,636.04 136.74,640.40 131.71,643.64 123.65,646.73"/>
        <lane id=":79_10_1" index="1" disallow="pedestrian" speed="13.89" length="28.77" shape="144.75,627.37 139.10,633.48 135.02,637.64 130.29,640.75 122.67,643.69"/>
    </edge>
    <edge id=":79_12" function="internal">
        <lane id=":79_12_0" index="0" disallow="pedestrian" speed="13.89" length="24.85" shape="120.70,637.60 127.45,634.95 131.60,632.13 135.17,628.37 140.16,622.91"/>
    </edge>
    <edge id=":79_13" function="internal">
        <lane id=":79_13_0" index="0" disallow="pedestrian" speed="13.89" length="28.89" shape="120.70,637.60 129.08,635.37 135.07,635.00 141.16,635.89 149.84,637.43"/>
        <lane id=":79_13_1" index="1" disallow="pedestrian" speed="13.89" length="28.89" shape="121.69,640.64 129.64,638.55 135.33,638.23 141.11,639.11 149.35,640.59"/>
    </edge>
    <edge id=":79_15" function="internal">
        <lane id=":79_15_0" index="0" disallow="pedestrian" speed="11.33" length="3.71" shape="121.69,640.64 125.39,640.41"/>
    </edge>
    <edge id=":79_17" function="internal">
        <lane id=":79_17_0" index="0" disallow="pedestrian" speed="11.33" length="22.15" shape="125.39,640.41 126.62,640.33 131.44,642.63 136.13,647.54 140.71,655.05"/>
    </edge>

    <edge id="-102" from="101" to="4" priority="-1">
        <lane id="-102_0" index="0" allow="pedestrian" speed="13.89" length="112.66" width="2.00" shape="334.99,537.34 300.92,644.73"/>
        <lane id="-102_1" index="1" disallow="pedestrian" speed="13.89" length="112.66" shape="332.51,536.55 298.44,643.94"/>
        <lane id="-102_2" index="2" disallow="pedestrian" speed="13.89" length="112.66" shape="329.46,535.59 295.39,642.98"/>
    </edge>
    <edge id="-104" from="103" to="10" priority="-1">
        <lane id="-104_0" index="0" allow="pedestrian" speed="13.89" length="86.91" width="2.00" shape="564.20,772.17 507.50,706.30"/>
        <lane id="-104_1" index="1" disallow="pedestrian" speed="13.89" length="86.91" shape="566.17,770.47 509.47,704.61"/>
        <lane id="-104_2" index="2" disallow="pedestrian" speed="13.89" length="86.91" shape="568.60,768.39 511.89,702.52"/>
    </edge>
    <edge id="-108" from="107" to="10" priority="-1">
        <lane id="-108_0" index="0" allow="pedestrian" speed="13.89" length="83.31" width="2.00" shape="463.85,781.58 489.80,702.42"/>
        <lane id="-108_1" index="1" disallow="pedestrian" speed="13.89" length="83.31" shape="466.32,782.39 492.27,703.23"/>
        <lane id="-108_2" index="2" disallow="pedestrian" speed="13.89" length="83.31" shape="469.36,783.39 495.31,704.23"/>
    </edge>
    <edge id="-109" from="101" to="16" priority="-1">
        <lane id="-109_0" index="0" allow="pedestrian" speed="13.89" length="91.12" width="2.00" shape="340.55,505.17 423.02,466.44"/>
        <lane id="-109_1" index="1" disallow="pedestrian" speed="13.89" length="91.12" shape="341.65,507.52 424.13,468.79"/>
        <lane id="-109_2" index="2" disallow="pedestrian" speed="13.89" length="91.12" shape="343.01,510.42 425.49,471.69"/>
    </edge>
    <edge id="-11" from="10" to="1" priority="-1">
        <lane id="-11_0" index="0" allow="pedestrian" speed="13.89" length="101.67" width="2.00" shape="490.84,690.51 403.90,637.80"/>
        <lane id="-11_1" index="1" disallow="pedestrian" speed="13.89" length="101.67" shape="492.19,688.29 405.24,635.58"/>
        <lane id="-11_2" index="2" disallow="pedestrian" speed="13.89" length="101.67" shape="493.84,685.55 406.90,632.84"/>
    </edge>
    <edge id="-115" from="114" to="16" priority="-1">
        <lane id="-115_0" index="0" allow="pedestrian" speed="13.89" length="147.90" width="2.00" shape="497.36,318.73 454.85,460.39"/>
        <lane id="-115_1" index="1" disallow="pedestrian" speed="13.89" length="147.90" shape="494.87,317.98 452.36,459.64"/>
        <lane id="-115_2" index="2" disallow="pedestrian" speed="13.89" length="147.90" shape="491.80,317.06 449.30,458.72"/>
    </edge>
    <edge id="-116" from="23" to="2" priority="-1">
        <lane id="-116_0" index="0" allow="pedestrian" speed="13.89" length="97.41" width="2.00" shape="327.59,789.42 389.00,713.81"/>
        <lane id="-116_1" index="1" disallow="pedestrian" speed="13.89" length="97.41" shape="329.61,791.06 391.02,715.45"/>
        <lane id="-116_2" index="2" disallow="pedestrian" speed="13.89" length="97.41" shape="332.09,793.08 393.50,717.46"/>
    </edge>
    <edge id="-117" from="107" to="2" priority="-1">
        <lane id="-117_0" index="0" allow="pedestrian" speed="13.89" length="79.69" width="2.00" shape="447.94,790.12 404.45,723.34"/>
        <lane id="-117_1" index="1" disallow="pedestrian" speed="13.89" length="79.69" shape="450.12,788.70 406.63,721.93"/>
        <lane id="-117_2" index="2" disallow="pedestrian" speed="13.89" length="79.69" shape="452.80,786.95 409.31,720.18"/>
    </edge>
    <edge id="-17" from="16" to="1" priority="-1">
        <lane id="-17_0" index="0" allow="pedestrian" speed="13.89" length="136.03" width="2.00" shape="445.79,487.01 400.73,615.36"/>
        <lane id="-17_1" index="1" disallow="pedestrian" speed="13.89" length="136.03" shape="443.34,486.15 398.28,614.50"/>
        <lane id="-17_2" index="2" disallow="pedestrian" speed="13.89" length="136.03" shape="440.32,485.09 395.26,613.44"/>
    </edge>
    <edge id="-22" from="21" to="4" priority="-1">
        <lane id="-22_0" index="0" allow="pedestrian" speed="13.89" length="86.82" width="2.00" shape="242.72,563.88 283.43,640.56"/>
        <lane id="-22_1" index="1" disallow="pedestrian" speed="13.89" length="86.82" shape="240.42,565.10 281.13,641.78"/>
        <lane id="-22_2" index="2" disallow="pedestrian" speed="13.89" length="86.82" shape="237.59,566.60 278.31,643.28"/>
    </edge>
    <edge id="-220" from="37" to="23" priority="-1">
        <lane id="-220_0" index="0" allow="pedestrian" speed="13.89" length="111.22" width="2.00" shape="205.01,750.45 307.06,794.70"/>
        <lane id="-220_1" index="1" disallow="pedestrian" speed="13.89" length="111.22" shape="203.98,752.84 306.02,797.08"/>
        <lane id="-220_2" index="2" disallow="pedestrian" speed="13.89" length="111.22" shape="202.71,755.78 304.75,800.02"/>
    </edge>
    <edge id="-221" from="79" to="37" priority="-1">
        <lane id="-221_0" index="0" allow="pedestrian" speed="13.89" length="94.37" width="2.00" shape="145.87,652.40 188.87,736.40"/>
        <lane id="-221_1" index="1" disallow="pedestrian" speed="13.89" length="94.37" shape="143.56,653.59 186.56,737.59"/>
        <lane id="-221_2" index="2" disallow="pedestrian" speed="13.89" length="94.37" shape="140.71,655.05 183.71,739.05"/>
    </edge>
    <edge id="-225" from="224" to="37" priority="-1">
        <lane id="-225_0" index="0" allow="pedestrian" speed="13.89" length="141.28" width="2.00" shape="93.54,867.83 177.01,753.85"/>
        <lane id="-225_1" index="1" disallow="pedestrian" speed="13.89" length="141.28" shape="95.64,869.37 179.11,755.39"/>
        <lane id="-225_2" index="2" disallow="pedestrian" speed="13.89" length="141.28" shape="98.22,871.26 181.69,757.28"/>
    </edge>
    <edge id="-227" from="226" to="79" priority="-1">
        <lane id="-227_0" index="0" allow="pedestrian" speed="13.89" length="63.92" width="2.00" shape="193.44,585.54 148.91,631.41"/>
        <lane id="-227_1" index="1" disallow="pedestrian" speed="13.89" length="63.92" shape="191.57,583.73 147.05,629.59"/>
        <lane id="-227_2" index="2" disallow="pedestrian" speed="13.89" length="63.92" shape="189.27,581.50 144.75,627.37"/>
    </edge>
    <edge id="-233" from="232" to="79" priority="-1">
        <lane id="-233_0" index="0" allow="pedestrian" speed="13.89" length="82.91" width="2.00" shape="40.99,660.56 119.91,635.12"/>
        <lane id="-233_1" index="1" disallow="pedestrian" speed="13.89" length="82.91" shape="41.79,663.03 120.70,637.60"/>
        <lane id="-233_2" index="2" disallow="pedestrian" speed="13.89" length="82.91" shape="42.77,666.08 121.69,640.64"/>
    </edge>
    <edge id="-234" from="226" to="101" priority="-1">
        <lane id="-234_0" index="0" allow="pedestrian" speed="13.89" length="113.92" width="2.00" shape="206.74,557.82 312.96,516.65"/>
        <lane id="-234_1" index="1" disallow="pedestrian" speed="13.89" length="113.92" shape="207.67,560.24 313.90,519.07"/>
        <lane id="-234_2" index="2" disallow="pedestrian" speed="13.89" length="113.92" shape="208.83,563.22 315.05,522.05"/>
    </edge>
    <edge id="-24" from="23" to="4" priority="-1">
        <lane id="-24_0" index="0" allow="pedestrian" speed="13.89" length="114.21" width="2.00" shape="309.71,792.00 283.67,680.80"/>
        <lane id="-24_1" index="1" disallow="pedestrian" speed="13.89" length="114.21" shape="312.25,791.41 286.20,680.21"/>
        <lane id="-24_2" index="2" disallow="pedestrian" speed="13.89" length="114.21" shape="315.36,790.68 289.32,679.48"/>
    </edge>
    <edge id="-248" from="247" to="101" priority="-1">
        <lane id="-248_0" index="0" allow="pedestrian" speed="13.89" length="136.62" width="2.00" shape="285.57,376.91 336.64,503.63"/>
        <lane id="-248_1" index="1" disallow="pedestrian" speed="13.89" length="136.62" shape="283.16,377.88 334.22,504.60"/>
        <lane id="-248_2" index="2" disallow="pedestrian" speed="13.89" length="136.62" shape="280.19,379.08 331.26,505.80"/>
    </edge>
    <edge id="-249" from="107" to="103" priority="-1">
        <lane id="-249_0" index="0" allow="pedestrian" speed="13.89" length="85.16" width="2.00" shape="479.40,792.05 562.98,775.70"/>
        <lane id="-249_1" index="1" disallow="pedestrian" speed="13.89" length="85.16" shape="479.90,794.60 563.47,778.26"/>
        <lane id="-249_2" index="2" disallow="pedestrian" speed="13.89" length="85.16" shape="480.51,797.74 564.09,781.40"/>
    </edge>
    <edge id="-255" from="254" to="103" priority="-1">
        <lane id="-255_0" index="0" allow="pedestrian" speed="13.89" length="66.44" width="2.00" shape="665.68,775.46 599.88,784.60"/>
        <lane id="-255_1" index="1" disallow="pedestrian" speed="13.89" length="66.44" shape="665.32,772.88 599.52,782.02"/>
        <lane id="-255_2" index="2" disallow="pedestrian" speed="13.89" length="66.44" shape="664.88,769.71 599.08,778.85"/>
    </edge>
    <edge id="-257" from="256" to="103" priority="-1">
        <lane id="-257_0" index="0" allow="pedestrian" speed="13.89" length="66.48" width="2.00" shape="627.11,708.35 595.78,766.99"/>
        <lane id="-257_1" index="1" disallow="pedestrian" speed="13.89" length="66.48" shape="624.82,707.12 593.49,765.76"/>
        <lane id="-257_2" index="2" disallow="pedestrian" speed="13.89" length="66.48" shape="622.00,705.61 590.67,764.25"/>
    </edge>
    <edge id="-261" from="260" to="107" priority="-1">
        <lane id="-261_0" index="0" allow="pedestrian" speed="13.89" length="75.60" width="2.00" shape="466.71,888.06 458.50,812.91"/>
        <lane id="-261_1" index="1" disallow="pedestrian" speed="13.89" length="75.60" shape="469.30,887.78 461.08,812.62"/>
        <lane id="-261_2" index="2" disallow="pedestrian" speed="13.89" length="75.60" shape="472.48,887.43 464.27,812.28"/>
    </edge>
    <edge id="-265" from="264" to="114" priority="-1">
        <lane id="-265_0" index="0" allow="pedestrian" speed="13.89" length="156.10" width="2.00" shape="324.89,294.67 480.98,296.45"/>
        <lane id="-265_1" index="1" disallow="pedestrian" speed="13.89" length="156.10" shape="324.86,297.27 480.95,299.05"/>
        <lane id="-265_2" index="2" disallow="pedestrian" speed="13.89" length="156.10" shape="324.82,300.47 480.91,302.25"/>
    </edge>
    <edge id="-267" from="266" to="114" priority="-1">
        <lane id="-267_0" index="0" allow="pedestrian" speed="13.89" length="147.94" width="2.00" shape="642.00,361.70 501.81,314.43"/>
        <lane id="-267_1" index="1" disallow="pedestrian" speed="13.89" length="147.94" shape="642.83,359.23 502.64,311.96"/>
        <lane id="-267_2" index="2" disallow="pedestrian" speed="13.89" length="147.94" shape="643.85,356.20 503.67,308.93"/>
    </edge>
    <edge id="-281" from="280" to="114" priority="-1">
        <lane id="-281_0" index="0" allow="pedestrian" speed="13.89" length="146.52" width="2.00" shape="463.61,147.43 498.21,289.80"/>
        <lane id="-281_1" index="1" disallow="pedestrian" speed="13.89" length="146.52" shape="461.08,148.04 495.69,290.42"/>
        <lane id="-281_2" index="2" disallow="pedestrian" speed="13.89" length="146.52" shape="457.97,148.80 492.58,291.17"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="62.19" width="2.00" shape="395.14,703.40 386.31,641.85"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="62.19" shape="397.71,703.04 388.88,641.48"/>
        <lane id="-3_2" index="2" disallow="pedestrian" speed="13.89" length="62.19" shape="400.88,702.58 392.05,641.02"/>
    </edge>
    <edge id="-38" from="37" to="4" priority="-1">
        <lane id="-38_0" index="0" allow="pedestrian" speed="13.89" length="97.26" width="2.00" shape="194.60,735.59 267.41,671.11"/>
        <lane id="-38_1" index="1" disallow="pedestrian" speed="13.89" length="97.26" shape="196.32,737.53 269.13,673.06"/>
        <lane id="-38_2" index="2" disallow="pedestrian" speed="13.89" length="97.26" shape="198.44,739.93 271.25,675.45"/>
    </edge>
    <edge id="-395" from="394" to="226" priority="-1">
        <lane id="-395_0" index="0" allow="pedestrian" speed="13.89" length="67.16" width="2.00" shape="176.19,486.17 200.13,548.93"/>
        <lane id="-395_1" index="1" disallow="pedestrian" speed="13.89" length="67.16" shape="173.76,487.10 197.70,549.85"/>
        <lane id="-395_2" index="2" disallow="pedestrian" speed="13.89" length="67.16" shape="170.77,488.24 194.71,550.99"/>
    </edge>
    <edge id="-413" from="412" to="226" priority="-1">
        <lane id="-413_0" index="0" allow="pedestrian" speed="13.89" length="147.22" width="2.00" shape="41.09,521.14 183.90,556.91"/>
        <lane id="-413_1" index="1" disallow="pedestrian" speed="13.89" length="147.22" shape="40.46,523.66 183.26,559.43"/>
        <lane id="-413_2" index="2" disallow="pedestrian" speed="13.89" length="147.22" shape="39.68,526.77 182.49,562.54"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="79.22" width="2.00" shape="302.87,649.09 376.23,619.19"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="79.22" shape="303.85,651.50 377.21,621.60"/>
        <lane id="-5_2" index="2" disallow="pedestrian" speed="13.89" length="79.22" shape="305.06,654.46 378.42,624.56"/>
    </edge>
    <edge id="-516" from="264" to="247" priority="-1">
        <lane id="-516_0" index="0" allow="pedestrian" speed="13.89" length="66.54" width="2.00" shape="323.85,309.96 289.34,366.84"/>
        <lane id="-516_1" index="1" disallow="pedestrian" speed="13.89" length="66.54" shape="321.63,308.61 287.11,365.50"/>
        <lane id="-516_2" index="2" disallow="pedestrian" speed="13.89" length="66.54" shape="318.89,306.95 284.38,363.84"/>
    </edge>
    <edge id="-524" from="523" to="247" priority="-1">
        <lane id="-524_0" index="0" allow="pedestrian" speed="13.89" length="166.01" width="2.00" shape="155.93,241.62 272.67,359.64"/>
        <lane id="-524_1" index="1" disallow="pedestrian" speed="13.89" length="166.01" shape="154.08,243.44 270.83,361.47"/>
        <lane id="-524_2" index="2" disallow="pedestrian" speed="13.89" length="166.01" shape="151.81,245.69 268.55,363.72"/>
    </edge>
    <edge id="-525" from="256" to="254" priority="-1">
        <lane id="-525_0" index="0" allow="pedestrian" speed="13.89" length="54.03" width="2.00" shape="643.04,699.67 673.93,744.00"/>
        <lane id="-525_1" index="1" disallow="pedestrian" speed="13.89" length="54.03" shape="640.91,701.15 671.79,745.49"/>
        <lane id="-525_2" index="2" disallow="pedestrian" speed="13.89" length="54.03" shape="638.28,702.98 669.17,747.32"/>
    </edge>
    <edge id="-529" from="528" to="254" priority="-1">
        <lane id="-529_0" index="0" allow="pedestrian" speed="13.89" length="100.76" width="2.00" shape="711.87,647.53 691.77,746.26"/>
        <lane id="-529_1" index="1" disallow="pedestrian" speed="13.89" length="100.76" shape="709.32,647.01 689.23,745.75"/>
        <lane id="-529_2" index="2" disallow="pedestrian" speed="13.89" length="100.76" shape="706.19,646.37 686.09,745.11"/>
    </edge>
    <edge id="-531" from="530" to="254" priority="-1">
        <lane id="-531_0" index="0" allow="pedestrian" speed="13.89" length="100.07" width="2.00" shape="655.31,876.83 670.83,777.98"/>
        <lane id="-531_1" index="1" disallow="pedestrian" speed="13.89" length="100.07" shape="657.88,877.24 673.40,778.38"/>
        <lane id="-531_2" index="2" disallow="pedestrian" speed="13.89" length="100.07" shape="661.04,877.73 676.56,778.88"/>
    </edge>
    <edge id="-541" from="540" to="254" priority="-1">
        <lane id="-541_0" index="0" allow="pedestrian" speed="13.89" length="117.82" width="2.00" shape="805.16,796.67 689.32,775.18"/>
        <lane id="-541_1" index="1" disallow="pedestrian" speed="13.89" length="117.82" shape="805.63,794.11 689.79,772.63"/>
        <lane id="-541_2" index="2" disallow="pedestrian" speed="13.89" length="117.82" shape="806.22,790.96 690.37,769.48"/>
    </edge>
    <edge id="-553" from="552" to="256" priority="-1">
        <lane id="-553_0" index="0" allow="pedestrian" speed="13.89" length="155.76" width="2.00" shape="691.08,529.20 640.73,676.60"/>
        <lane id="-553_1" index="1" disallow="pedestrian" speed="13.89" length="155.76" shape="688.62,528.36 638.27,675.76"/>
        <lane id="-553_2" index="2" disallow="pedestrian" speed="13.89" length="155.76" shape="685.59,527.33 635.24,674.73"/>
    </edge>
    <edge id="-565" from="564" to="256" priority="-1">
        <lane id="-565_0" index="0" allow="pedestrian" speed="13.89" length="95.48" width="2.00" shape="565.25,596.46 623.12,672.40"/>
        <lane id="-565_1" index="1" disallow="pedestrian" speed="13.89" length="95.48" shape="563.18,598.04 621.05,673.98"/>
        <lane id="-565_2" index="2" disallow="pedestrian" speed="13.89" length="95.48" shape="560.63,599.98 618.51,675.92"/>
    </edge>
    <edge id="-571" from="570" to="260" priority="-1">
        <lane id="-571_0" index="0" allow="pedestrian" speed="13.89" length="152.02" width="2.00" shape="494.34,1065.98 470.71,915.81"/>
        <lane id="-571_1" index="1" disallow="pedestrian" speed="13.89" length="152.02" shape="496.91,1065.58 473.28,915.40"/>
        <lane id="-571_2" index="2" disallow="pedestrian" speed="13.89" length="152.02" shape="500.07,1065.08 476.44,914.90"/>
    </edge>
    <edge id="-573" from="572" to="260" priority="-1">
        <lane id="-573_0" index="0" allow="pedestrian" speed="13.89" length="76.18" width="2.00" shape="560.14,929.38 487.49,906.43"/>
        <lane id="-573_1" index="1" disallow="pedestrian" speed="13.89" length="76.18" shape="560.92,926.90 488.28,903.95"/>
        <lane id="-573_2" index="2" disallow="pedestrian" speed="13.89" length="76.18" shape="561.89,923.85 489.24,900.90"/>
    </edge>
    <edge id="-575" from="574" to="260" priority="-1">
        <lane id="-575_0" index="0" allow="pedestrian" speed="13.89" length="151.39" width="2.00" shape="357.63,1020.21 456.11,905.23"/>
        <lane id="-575_1" index="1" disallow="pedestrian" speed="13.89" length="151.39" shape="359.60,1021.90 458.09,906.92"/>
        <lane id="-575_2" index="2" disallow="pedestrian" speed="13.89" length="151.39" shape="362.03,1023.98 460.52,909.00"/>
    </edge>
    <edge id="-577" from="552" to="266" priority="-1">
        <lane id="-577_0" index="0" allow="pedestrian" speed="13.89" length="144.31" width="2.00" shape="677.11,523.93 653.51,381.57"/>
        <lane id="-577_1" index="1" disallow="pedestrian" speed="13.89" length="144.31" shape="679.68,523.51 656.08,381.14"/>
        <lane id="-577_2" index="2" disallow="pedestrian" speed="13.89" length="144.31" shape="682.84,522.98 659.24,380.62"/>
    </edge>
    <edge id="-583" from="582" to="266" priority="-1">
        <lane id="-583_0" index="0" allow="pedestrian" speed="13.89" length="133.63" width="2.00" shape="558.01,478.62 638.37,371.85"/>
        <lane id="-583_1" index="1" disallow="pedestrian" speed="13.89" length="133.63" shape="560.09,480.18 640.45,373.42"/>
        <lane id="-583_2" index="2" disallow="pedestrian" speed="13.89" length="133.63" shape="562.64,482.11 643.01,375.34"/>
    </edge>
    <edge id="-587" from="586" to="280" priority="-1">
        <lane id="-587_0" index="0" allow="pedestrian" speed="13.89" length="150.52" width="2.00" shape="530.18,3.25 464.08,138.49"/>
        <lane id="-587_1" index="1" disallow="pedestrian" speed="13.89" length="150.52" shape="527.84,2.11 461.75,137.34"/>
        <lane id="-587_2" index="2" disallow="pedestrian" speed="13.89" length="150.52" shape="524.97,0.70 458.87,135.94"/>
    </edge>
    <edge id="-593" from="592" to="280" priority="-1">
        <lane id="-593_0" index="0" allow="pedestrian" speed="13.89" length="93.52" width="2.00" shape="352.77,134.54 446.29,133.91"/>
        <lane id="-593_1" index="1" disallow="pedestrian" speed="13.89" length="93.52" shape="352.79,137.14 446.31,136.51"/>
        <lane id="-593_2" index="2" disallow="pedestrian" speed="13.89" length="93.52" shape="352.81,140.34 446.33,139.71"/>
    </edge>
    <edge id="-595" from="594" to="224" priority="-1">
        <lane id="-595_0" index="0" allow="pedestrian" speed="13.89" length="132.21" width="2.00" shape="105.78,1026.77 83.98,896.37"/>
        <lane id="-595_1" index="1" disallow="pedestrian" speed="13.89" length="132.21" shape="108.35,1026.34 86.55,895.94"/>
        <lane id="-595_2" index="2" disallow="pedestrian" speed="13.89" length="132.21" shape="111.50,1025.81 89.70,895.41"/>
    </edge>
    <edge id="-597" from="596" to="224" priority="-1">
        <lane id="-597_0" index="0" allow="pedestrian" speed="13.89" length="120.86" width="2.00" shape="41.59,756.61 89.84,867.42"/>
        <lane id="-597_1" index="1" disallow="pedestrian" speed="13.89" length="120.86" shape="39.21,757.64 87.45,868.46"/>
        <lane id="-597_2" index="2" disallow="pedestrian" speed="13.89" length="120.86" shape="36.28,758.92 84.52,869.74"/>
    </edge>
    <edge id="-601" from="600" to="224" priority="-1">
        <lane id="-601_0" index="0" allow="pedestrian" speed="13.89" length="76.08" width="2.00" shape="-0.54,884.82 75.34,879.25"/>
        <lane id="-601_1" index="1" disallow="pedestrian" speed="13.89" length="76.08" shape="-0.35,887.41 75.53,881.85"/>
        <lane id="-601_2" index="2" disallow="pedestrian" speed="13.89" length="76.08" shape="-0.12,890.60 75.76,885.04"/>
    </edge>
    <edge id="-80" from="79" to="4" priority="-1">
        <lane id="-80_0" index="0" allow="pedestrian" speed="13.89" length="119.84" width="2.00" shape="150.23,634.86 268.67,653.12"/>
        <lane id="-80_1" index="1" disallow="pedestrian" speed="13.89" length="119.84" shape="149.84,637.43 268.28,655.68"/>
        <lane id="-80_2" index="2" disallow="pedestrian" speed="13.89" length="119.84" shape="149.35,640.59 267.79,658.85"/>
    </edge>
    <edge id="102" from="4" to="101" priority="-1">
        <lane id="102_0" index="0" allow="pedestrian" speed="13.89" length="112.66" width="2.00" shape="286.81,640.25 320.88,532.87"/>
        <lane id="102_1" index="1" disallow="pedestrian" speed="13.89" length="112.66" shape="289.29,641.04 323.36,533.65"/>
        <lane id="102_2" index="2" disallow="pedestrian" speed="13.89" length="112.66" shape="292.34,642.01 326.41,534.62"/>
    </edge>
    <edge id="104" from="10" to="103" priority="-1">
        <lane id="104_0" index="0" allow="pedestrian" speed="13.89" length="86.91" width="2.00" shape="518.71,696.65 575.42,762.52"/>
        <lane id="104_1" index="1" disallow="pedestrian" speed="13.89" length="86.91" shape="516.74,698.35 573.45,764.21"/>
        <lane id="104_2" index="2" disallow="pedestrian" speed="13.89" length="86.91" shape="514.32,700.43 571.02,766.30"/>
    </edge>
    <edge id="108" from="10" to="107" priority="-1">
        <lane id="108_0" index="0" allow="pedestrian" speed="13.89" length="83.31" width="2.00" shape="503.86,707.03 477.91,786.19"/>
        <lane id="108_1" index="1" disallow="pedestrian" speed="13.89" length="83.31" shape="501.39,706.22 475.44,785.38"/>
        <lane id="108_2" index="2" disallow="pedestrian" speed="13.89" length="83.31" shape="498.35,705.22 472.40,784.39"/>
    </edge>
    <edge id="109" from="16" to="101" priority="-1">
        <lane id="109_0" index="0" allow="pedestrian" speed="13.89" length="91.12" width="2.00" shape="429.31,479.83 346.84,518.56"/>
        <lane id="109_1" index="1" disallow="pedestrian" speed="13.89" length="91.12" shape="428.21,477.48 345.73,516.21"/>
        <lane id="109_2" index="2" disallow="pedestrian" speed="13.89" length="91.12" shape="426.85,474.58 344.37,513.31"/>
    </edge>
    <edge id="11" from="1" to="10" priority="-1">
        <lane id="11_0" index="0" allow="pedestrian" speed="13.89" length="101.67" width="2.00" shape="411.57,625.15 498.51,677.86"/>
        <lane id="11_1" index="1" disallow="pedestrian" speed="13.89" length="101.67" shape="410.22,627.37 497.16,680.08"/>
        <lane id="11_2" index="2" disallow="pedestrian" speed="13.89" length="101.67" shape="408.56,630.11 495.50,682.82"/>
    </edge>
    <edge id="115" from="16" to="114" priority="-1">
        <lane id="115_0" index="0" allow="pedestrian" speed="13.89" length="147.90" width="2.00" shape="440.68,456.13 483.18,314.48"/>
        <lane id="115_1" index="1" disallow="pedestrian" speed="13.89" length="147.90" shape="443.17,456.88 485.67,315.22"/>
        <lane id="115_2" index="2" disallow="pedestrian" speed="13.89" length="147.90" shape="446.23,457.80 488.74,316.14"/>
    </edge>
    <edge id="116" from="2" to="23" priority="-1">
        <lane id="116_0" index="0" allow="pedestrian" speed="13.89" length="97.41" width="2.00" shape="400.49,723.14 339.08,798.75"/>
        <lane id="116_1" index="1" disallow="pedestrian" speed="13.89" length="97.41" shape="398.47,721.50 337.06,797.11"/>
        <lane id="116_2" index="2" disallow="pedestrian" speed="13.89" length="97.41" shape="395.98,719.48 334.58,795.09"/>
    </edge>
    <edge id="117" from="2" to="107" priority="-1">
        <lane id="117_0" index="0" allow="pedestrian" speed="13.89" length="79.69" width="2.00" shape="416.85,715.27 460.35,782.04"/>
        <lane id="117_1" index="1" disallow="pedestrian" speed="13.89" length="79.69" shape="414.68,716.69 458.17,783.46"/>
        <lane id="117_2" index="2" disallow="pedestrian" speed="13.89" length="79.69" shape="411.99,718.43 455.49,785.21"/>
    </edge>
    <edge id="17" from="1" to="16" priority="-1">
        <lane id="17_0" index="0" allow="pedestrian" speed="13.89" length="136.03" width="2.00" shape="386.77,610.46 431.83,482.11"/>
        <lane id="17_1" index="1" disallow="pedestrian" speed="13.89" length="136.03" shape="389.22,611.32 434.28,482.97"/>
        <lane id="17_2" index="2" disallow="pedestrian" speed="13.89" length="136.03" shape="392.24,612.38 437.30,484.03"/>
    </edge>
    <edge id="22" from="4" to="21" priority="-1">
        <lane id="22_0" index="0" allow="pedestrian" speed="13.89" length="86.82" width="2.00" shape="270.36,647.50 229.64,570.82"/>
        <lane id="22_1" index="1" disallow="pedestrian" speed="13.89" length="86.82" shape="272.65,646.28 231.94,569.60"/>
        <lane id="22_2" index="2" disallow="pedestrian" speed="13.89" length="86.82" shape="275.48,644.78 234.77,568.10"/>
    </edge>
    <edge id="220" from="23" to="37" priority="-1">
        <lane id="220_0" index="0" allow="pedestrian" speed="13.89" length="111.22" width="2.00" shape="301.17,808.28 199.13,764.03"/>
        <lane id="220_1" index="1" disallow="pedestrian" speed="13.89" length="111.22" shape="302.21,805.89 200.16,761.65"/>
        <lane id="220_2" index="2" disallow="pedestrian" speed="13.89" length="111.22" shape="303.48,802.96 201.43,758.71"/>
    </edge>
    <edge id="221" from="37" to="79" priority="-1">
        <lane id="221_0" index="0" allow="pedestrian" speed="13.89" length="94.37" width="2.00" shape="175.70,743.15 132.70,659.15"/>
        <lane id="221_1" index="1" disallow="pedestrian" speed="13.89" length="94.37" shape="178.01,741.96 135.01,657.96"/>
        <lane id="221_2" index="2" disallow="pedestrian" speed="13.89" length="94.37" shape="180.86,740.51 137.86,656.50"/>
    </edge>
    <edge id="225" from="37" to="224" priority="-1">
        <lane id="225_0" index="0" allow="pedestrian" speed="13.89" length="141.28" width="2.00" shape="188.95,762.60 105.48,876.58"/>
        <lane id="225_1" index="1" disallow="pedestrian" speed="13.89" length="141.28" shape="186.86,761.06 103.39,875.04"/>
        <lane id="225_2" index="2" disallow="pedestrian" speed="13.89" length="141.28" shape="184.28,759.17 100.80,873.15"/>
    </edge>
    <edge id="227" from="79" to="226" priority="-1">
        <lane id="227_0" index="0" allow="pedestrian" speed="13.89" length="63.92" width="2.00" shape="138.29,621.10 182.82,575.23"/>
        <lane id="227_1" index="1" disallow="pedestrian" speed="13.89" length="63.92" shape="140.16,622.91 184.68,577.04"/>
        <lane id="227_2" index="2" disallow="pedestrian" speed="13.89" length="63.92" shape="142.46,625.14 186.98,579.27"/>
    </edge>
    <edge id="233" from="79" to="232" priority="-1">
        <lane id="233_0" index="0" allow="pedestrian" speed="13.89" length="82.91" width="2.00" shape="124.45,649.21 45.53,674.64"/>
        <lane id="233_1" index="1" disallow="pedestrian" speed="13.89" length="82.91" shape="123.65,646.73 44.73,672.17"/>
        <lane id="233_2" index="2" disallow="pedestrian" speed="13.89" length="82.91" shape="122.67,643.69 43.75,669.12"/>
    </edge>
    <edge id="234" from="101" to="226" priority="-1">
        <lane id="234_0" index="0" allow="pedestrian" speed="13.89" length="113.92" width="2.00" shape="318.31,530.45 212.08,571.62"/>
        <lane id="234_1" index="1" disallow="pedestrian" speed="13.89" length="113.92" shape="317.37,528.02 211.14,569.19"/>
        <lane id="234_2" index="2" disallow="pedestrian" speed="13.89" length="113.92" shape="316.21,525.04 209.99,566.21"/>
    </edge>
    <edge id="24" from="4" to="23" priority="-1">
        <lane id="24_0" index="0" allow="pedestrian" speed="13.89" length="114.21" width="2.00" shape="298.08,677.42 324.12,788.62"/>
        <lane id="24_1" index="1" disallow="pedestrian" speed="13.89" length="114.21" shape="295.55,678.02 321.59,789.22"/>
        <lane id="24_2" index="2" disallow="pedestrian" speed="13.89" length="114.21" shape="292.43,678.75 318.48,789.95"/>
    </edge>
    <edge id="248" from="101" to="247" priority="-1">
        <lane id="248_0" index="0" allow="pedestrian" speed="13.89" length="136.62" width="2.00" shape="322.91,509.16 271.85,382.44"/>
        <lane id="248_1" index="1" disallow="pedestrian" speed="13.89" length="136.62" shape="325.32,508.19 274.26,381.47"/>
        <lane id="248_2" index="2" disallow="pedestrian" speed="13.89" length="136.62" shape="328.29,506.99 277.23,380.27"/>
    </edge>
    <edge id="249" from="103" to="107" priority="-1">
        <lane id="249_0" index="0" allow="pedestrian" speed="13.89" length="85.16" width="2.00" shape="565.82,790.23 482.24,806.57"/>
        <lane id="249_1" index="1" disallow="pedestrian" speed="13.89" length="85.16" shape="565.32,787.68 481.74,804.02"/>
        <lane id="249_2" index="2" disallow="pedestrian" speed="13.89" length="85.16" shape="564.70,784.54 481.12,800.88"/>
    </edge>
    <edge id="255" from="103" to="254" priority="-1">
        <lane id="255_0" index="0" allow="pedestrian" speed="13.89" length="66.44" width="2.00" shape="597.84,769.94 663.65,760.80"/>
        <lane id="255_1" index="1" disallow="pedestrian" speed="13.89" length="66.44" shape="598.20,772.51 664.00,763.37"/>
        <lane id="255_2" index="2" disallow="pedestrian" speed="13.89" length="66.44" shape="598.64,775.68 664.44,766.54"/>
    </edge>
    <edge id="257" from="103" to="256" priority="-1">
        <lane id="257_0" index="0" allow="pedestrian" speed="13.89" length="66.48" width="2.00" shape="582.73,760.01 614.06,701.37"/>
        <lane id="257_1" index="1" disallow="pedestrian" speed="13.89" length="66.48" shape="585.02,761.24 616.35,702.60"/>
        <lane id="257_2" index="2" disallow="pedestrian" speed="13.89" length="66.48" shape="587.84,762.74 619.17,704.11"/>
    </edge>
    <edge id="261" from="107" to="260" priority="-1">
        <lane id="261_0" index="0" allow="pedestrian" speed="13.89" length="75.60" width="2.00" shape="473.21,811.30 481.42,886.45"/>
        <lane id="261_1" index="1" disallow="pedestrian" speed="13.89" length="75.60" shape="470.63,811.58 478.84,886.73"/>
        <lane id="261_2" index="2" disallow="pedestrian" speed="13.89" length="75.60" shape="467.45,811.93 475.66,887.08"/>
    </edge>
    <edge id="265" from="114" to="264" priority="-1">
        <lane id="265_0" index="0" allow="pedestrian" speed="13.89" length="156.10" width="2.00" shape="480.81,311.25 324.72,309.47"/>
        <lane id="265_1" index="1" disallow="pedestrian" speed="13.89" length="156.10" shape="480.84,308.65 324.75,306.87"/>
        <lane id="265_2" index="2" disallow="pedestrian" speed="13.89" length="156.10" shape="480.88,305.45 324.78,303.67"/>
    </edge>
    <edge id="267" from="114" to="266" priority="-1">
        <lane id="267_0" index="0" allow="pedestrian" speed="13.89" length="147.94" width="2.00" shape="506.54,300.40 646.73,347.67"/>
        <lane id="267_1" index="1" disallow="pedestrian" speed="13.89" length="147.94" shape="505.71,302.87 645.90,350.14"/>
        <lane id="267_2" index="2" disallow="pedestrian" speed="13.89" length="147.94" shape="504.69,305.90 644.87,353.17"/>
    </edge>
    <edge id="281" from="114" to="280" priority="-1">
        <lane id="281_0" index="0" allow="pedestrian" speed="13.89" length="146.52" width="2.00" shape="483.83,293.30 449.22,150.93"/>
        <lane id="281_1" index="1" disallow="pedestrian" speed="13.89" length="146.52" shape="486.36,292.68 451.75,150.31"/>
        <lane id="281_2" index="2" disallow="pedestrian" speed="13.89" length="146.52" shape="489.47,291.93 454.86,149.56"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="62.19" width="2.00" shape="400.96,639.74 409.79,701.30"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="62.19" shape="398.39,640.11 407.22,701.67"/>
        <lane id="3_2" index="2" disallow="pedestrian" speed="13.89" length="62.19" shape="395.22,640.57 404.05,702.13"/>
    </edge>
    <edge id="38" from="4" to="37" priority="-1">
        <lane id="38_0" index="0" allow="pedestrian" speed="13.89" length="97.26" width="2.00" shape="277.22,682.19 204.41,746.67"/>
        <lane id="38_1" index="1" disallow="pedestrian" speed="13.89" length="97.26" shape="275.50,680.24 202.69,744.72"/>
        <lane id="38_2" index="2" disallow="pedestrian" speed="13.89" length="97.26" shape="273.38,677.85 200.57,742.32"/>
    </edge>
    <edge id="395" from="226" to="394" priority="-1">
        <lane id="395_0" index="0" allow="pedestrian" speed="13.89" length="67.16" width="2.00" shape="186.30,554.20 162.37,491.45"/>
        <lane id="395_1" index="1" disallow="pedestrian" speed="13.89" length="67.16" shape="188.73,553.27 164.80,490.52"/>
        <lane id="395_2" index="2" disallow="pedestrian" speed="13.89" length="67.16" shape="191.72,552.13 167.79,489.38"/>
    </edge>
    <edge id="413" from="226" to="412" priority="-1">
        <lane id="413_0" index="0" allow="pedestrian" speed="13.89" length="147.22" width="2.00" shape="180.30,571.27 37.49,535.50"/>
        <lane id="413_1" index="1" disallow="pedestrian" speed="13.89" length="147.22" shape="180.93,568.74 38.12,532.98"/>
        <lane id="413_2" index="2" disallow="pedestrian" speed="13.89" length="147.22" shape="181.71,565.64 38.90,529.87"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="79.22" width="2.00" shape="381.81,632.90 308.45,662.79"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="79.22" shape="380.83,630.49 307.47,660.39"/>
        <lane id="5_2" index="2" disallow="pedestrian" speed="13.89" length="79.22" shape="379.62,627.53 306.26,657.42"/>
    </edge>
    <edge id="516" from="247" to="264" priority="-1">
        <lane id="516_0" index="0" allow="pedestrian" speed="13.89" length="66.54" width="2.00" shape="276.68,359.17 311.20,302.28"/>
        <lane id="516_1" index="1" disallow="pedestrian" speed="13.89" length="66.54" shape="278.91,360.52 313.42,303.63"/>
        <lane id="516_2" index="2" disallow="pedestrian" speed="13.89" length="66.54" shape="281.64,362.18 316.16,305.29"/>
    </edge>
    <edge id="524" from="247" to="523" priority="-1">
        <lane id="524_0" index="0" allow="pedestrian" speed="13.89" length="166.01" width="2.00" shape="262.15,370.05 145.41,252.02"/>
        <lane id="524_1" index="1" disallow="pedestrian" speed="13.89" length="166.01" shape="264.00,368.22 147.26,250.20"/>
        <lane id="524_2" index="2" disallow="pedestrian" speed="13.89" length="166.01" shape="266.28,365.97 149.53,247.95"/>
    </edge>
    <edge id="525" from="254" to="256" priority="-1">
        <lane id="525_0" index="0" allow="pedestrian" speed="13.89" length="54.03" width="2.00" shape="661.78,752.46 630.90,708.12"/>
        <lane id="525_1" index="1" disallow="pedestrian" speed="13.89" length="54.03" shape="663.92,750.98 633.03,706.64"/>
        <lane id="525_2" index="2" disallow="pedestrian" speed="13.89" length="54.03" shape="666.54,749.15 635.66,704.81"/>
    </edge>
    <edge id="529" from="254" to="528" priority="-1">
        <lane id="529_0" index="0" allow="pedestrian" speed="13.89" length="100.76" width="2.00" shape="677.27,743.31 697.37,644.57"/>
        <lane id="529_1" index="1" disallow="pedestrian" speed="13.89" length="100.76" shape="679.82,743.83 699.92,645.09"/>
        <lane id="529_2" index="2" disallow="pedestrian" speed="13.89" length="100.76" shape="682.95,744.47 703.05,645.73"/>
    </edge>
    <edge id="531" from="254" to="530" priority="-1">
        <lane id="531_0" index="0" allow="pedestrian" speed="13.89" length="100.07" width="2.00" shape="685.45,780.27 669.93,879.13"/>
        <lane id="531_1" index="1" disallow="pedestrian" speed="13.89" length="100.07" shape="682.89,779.87 667.36,878.72"/>
        <lane id="531_2" index="2" disallow="pedestrian" speed="13.89" length="100.07" shape="679.72,779.37 664.20,878.23"/>
    </edge>
    <edge id="541" from="254" to="540" priority="-1">
        <lane id="541_0" index="0" allow="pedestrian" speed="13.89" length="117.82" width="2.00" shape="692.02,760.63 807.86,782.11"/>
        <lane id="541_1" index="1" disallow="pedestrian" speed="13.89" length="117.82" shape="691.54,763.19 807.39,784.67"/>
        <lane id="541_2" index="2" disallow="pedestrian" speed="13.89" length="117.82" shape="690.96,766.34 806.80,787.82"/>
    </edge>
    <edge id="553" from="256" to="552" priority="-1">
        <lane id="553_0" index="0" allow="pedestrian" speed="13.89" length="155.76" width="2.00" shape="626.72,671.82 677.07,524.42"/>
        <lane id="553_1" index="1" disallow="pedestrian" speed="13.89" length="155.76" shape="629.18,672.66 679.53,525.26"/>
        <lane id="553_2" index="2" disallow="pedestrian" speed="13.89" length="155.76" shape="632.21,673.69 682.56,526.29"/>
    </edge>
    <edge id="565" from="256" to="564" priority="-1">
        <lane id="565_0" index="0" allow="pedestrian" speed="13.89" length="95.48" width="2.00" shape="611.35,681.38 553.47,605.44"/>
        <lane id="565_1" index="1" disallow="pedestrian" speed="13.89" length="95.48" shape="613.42,679.80 555.54,603.86"/>
        <lane id="565_2" index="2" disallow="pedestrian" speed="13.89" length="95.48" shape="615.96,677.86 558.09,601.92"/>
    </edge>
    <edge id="571" from="260" to="570" priority="-1">
        <lane id="571_0" index="0" allow="pedestrian" speed="13.89" length="152.02" width="2.00" shape="485.33,913.51 508.96,1063.68"/>
        <lane id="571_1" index="1" disallow="pedestrian" speed="13.89" length="152.02" shape="482.76,913.91 506.39,1064.08"/>
        <lane id="571_2" index="2" disallow="pedestrian" speed="13.89" length="152.02" shape="479.60,914.41 503.23,1064.58"/>
    </edge>
    <edge id="573" from="260" to="572" priority="-1">
        <lane id="573_0" index="0" allow="pedestrian" speed="13.89" length="76.18" width="2.00" shape="491.95,892.32 564.60,915.26"/>
        <lane id="573_1" index="1" disallow="pedestrian" speed="13.89" length="76.18" shape="491.17,894.80 563.82,917.74"/>
        <lane id="573_2" index="2" disallow="pedestrian" speed="13.89" length="76.18" shape="490.21,897.85 562.85,920.79"/>
    </edge>
    <edge id="575" from="260" to="574" priority="-1">
        <lane id="575_0" index="0" allow="pedestrian" speed="13.89" length="151.39" width="2.00" shape="467.35,914.85 368.87,1029.83"/>
        <lane id="575_1" index="1" disallow="pedestrian" speed="13.89" length="151.39" shape="465.38,913.16 366.90,1028.14"/>
        <lane id="575_2" index="2" disallow="pedestrian" speed="13.89" length="151.39" shape="462.95,911.08 364.47,1026.06"/>
    </edge>
    <edge id="577" from="266" to="552" priority="-1">
        <lane id="577_0" index="0" allow="pedestrian" speed="13.89" length="144.31" width="2.00" shape="668.11,379.15 691.71,521.51"/>
        <lane id="577_1" index="1" disallow="pedestrian" speed="13.89" length="144.31" shape="665.55,379.57 689.15,521.94"/>
        <lane id="577_2" index="2" disallow="pedestrian" speed="13.89" length="144.31" shape="662.39,380.09 685.99,522.46"/>
    </edge>
    <edge id="583" from="266" to="582" priority="-1">
        <lane id="583_0" index="0" allow="pedestrian" speed="13.89" length="133.63" width="2.00" shape="650.20,380.75 569.83,487.52"/>
        <lane id="583_1" index="1" disallow="pedestrian" speed="13.89" length="133.63" shape="648.12,379.19 567.75,485.96"/>
        <lane id="583_2" index="2" disallow="pedestrian" speed="13.89" length="133.63" shape="645.56,377.27 565.20,484.03"/>
    </edge>
    <edge id="587" from="280" to="586" priority="-1">
        <lane id="587_0" index="0" allow="pedestrian" speed="13.89" length="150.52" width="2.00" shape="450.79,131.99 516.88,-3.25"/>
        <lane id="587_1" index="1" disallow="pedestrian" speed="13.89" length="150.52" shape="453.12,133.13 519.22,-2.11"/>
        <lane id="587_2" index="2" disallow="pedestrian" speed="13.89" length="150.52" shape="456.00,134.53 522.09,-0.70"/>
    </edge>
    <edge id="593" from="280" to="592" priority="-1">
        <lane id="593_0" index="0" allow="pedestrian" speed="13.89" length="93.52" width="2.00" shape="446.39,148.71 352.87,149.34"/>
        <lane id="593_1" index="1" disallow="pedestrian" speed="13.89" length="93.52" shape="446.37,146.11 352.85,146.74"/>
        <lane id="593_2" index="2" disallow="pedestrian" speed="13.89" length="93.52" shape="446.35,142.91 352.83,143.54"/>
    </edge>
    <edge id="595" from="224" to="594" priority="-1">
        <lane id="595_0" index="0" allow="pedestrian" speed="13.89" length="132.21" width="2.00" shape="98.58,893.93 120.38,1024.33"/>
        <lane id="595_1" index="1" disallow="pedestrian" speed="13.89" length="132.21" shape="96.02,894.35 117.81,1024.76"/>
        <lane id="595_2" index="2" disallow="pedestrian" speed="13.89" length="132.21" shape="92.86,894.88 114.66,1025.29"/>
    </edge>
    <edge id="597" from="224" to="596" priority="-1">
        <lane id="597_0" index="0" allow="pedestrian" speed="13.89" length="120.86" width="2.00" shape="76.27,873.33 28.03,762.51"/>
        <lane id="597_1" index="1" disallow="pedestrian" speed="13.89" length="120.86" shape="78.65,872.29 30.41,761.48"/>
        <lane id="597_2" index="2" disallow="pedestrian" speed="13.89" length="120.86" shape="81.59,871.02 33.34,760.20"/>
    </edge>
    <edge id="601" from="224" to="600" priority="-1">
        <lane id="601_0" index="0" allow="pedestrian" speed="13.89" length="76.08" width="2.00" shape="76.42,894.01 0.54,899.58"/>
        <lane id="601_1" index="1" disallow="pedestrian" speed="13.89" length="76.08" shape="76.23,891.42 0.35,896.99"/>
        <lane id="601_2" index="2" disallow="pedestrian" speed="13.89" length="76.08" shape="76.00,888.23 0.12,893.80"/>
    </edge>
    <edge id="80" from="4" to="79" priority="-1">
        <lane id="80_0" index="0" allow="pedestrian" speed="13.89" length="119.84" width="2.00" shape="266.42,667.74 147.98,649.48"/>
        <lane id="80_1" index="1" disallow="pedestrian" speed="13.89" length="119.84" shape="266.82,665.17 148.37,646.91"/>
        <lane id="80_2" index="2" disallow="pedestrian" speed="13.89" length="119.84" shape="267.30,662.01 148.86,643.75"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="10" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="101" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="103" type="static" programID="0" offset="0">
        <phase duration="24" state="GGggrrrrrrrrGGGG"/>
        <phase duration="3"  state="GGggrrrrrrrryyyy"/>
        <phase duration="6"  state="GGGGrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="24" state="rrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrrGyyyyrrr"/>
        <phase duration="24" state="rrrrGGGGGrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="107" type="static" programID="0" offset="0">
        <phase duration="27" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrrGyyyrrrr"/>
        <phase duration="27" state="rrrrGGGGGrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrrrrr"/>
        <phase duration="27" state="GrrrrrrrrrrrGGGG"/>
        <phase duration="3"  state="Grrrrrrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="114" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="16" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="41" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyyrr"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="224" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="226" type="static" programID="0" offset="0">
        <phase duration="24" state="GGggrrrrrrrrGGGG"/>
        <phase duration="3"  state="GGggrrrrrrrryyyy"/>
        <phase duration="6"  state="GGGGrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="24" state="rrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrrGyyyyrrr"/>
        <phase duration="24" state="rrrrGGGGGrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="23" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="247" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="254" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrrGGGggrrrrrrrrrrGGGGg"/>
        <phase duration="3"  state="rrrrryyyggrrrrrrrrrryyyyg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrrrrrrrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="21" state="GGGggrrrrrrrrrrGGGGgrrrrr"/>
        <phase duration="3"  state="yyyggrrrrrrrrrryyyygrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrrrrrrrGrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrrrrrrrryrrrrr"/>
        <phase duration="21" state="rrrrrrrrrrGGGGGGrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyyyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="256" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="260" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="37" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryygrrrryyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrry"/>
    </tlLogic>
    <tlLogic id="266" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="41" state="GrrrrrGGG"/>
        <phase duration="3"  state="yrrrrryyy"/>
        <phase duration="1"  state="rrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="280" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="37" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="17" state="GGGGggrrrrrrrrrrrrGGGGggrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyggrrrrrrrrrrrryyyyggrrrrrrrrrrrr"/>
        <phase duration="6"  state="rrrrGGrrrrrrrrrrrrrrrrGGrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyrrrrrrrrrrrrrrrryyrrrrrrrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="17" state="rrrrrrGGGGggrrrrrrrrrrrrGGGGggrrrrrr"/>
        <phase duration="3"  state="rrrrrryyyyggrrrrrrrrrrrryyyyggrrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrrGGrrrrrrrrrrrrrrrrGGrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyrrrrrrrrrrrrrrrryyrrrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="17" state="rrrrrrrrrrrrgggGggrrrrrrrrrrrrGGGggg"/>
        <phase duration="3"  state="rrrrrrrrrrrrgggyggrrrrrrrrrrrryyyggg"/>
        <phase duration="6"  state="rrrrrrrrrrrrgggrGGrrrrrrrrrrrrrrrGGg"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyryyrrrrrrrrrrrrrrryyy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="79" type="static" programID="0" offset="0">
        <phase duration="27" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrrGyyyrrrryyyy"/>
        <phase duration="27" state="GGGGGrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrrrrrrr"/>
        <phase duration="27" state="rrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyGrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="390.83" y="621.23" incLanes="-3_0 -3_1 -3_2 -11_0 -11_1 -11_2 -17_0 -17_1 -17_2 -5_0 -5_1 -5_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_15_0 :1_4_0 :1_5_0 :1_5_1 :1_16_0 :1_8_0 :1_9_0 :1_9_1 :1_17_0 :1_12_0 :1_13_0 :1_18_0" shape="385.32,641.99 401.95,639.60 401.98,638.62 402.17,638.38 402.46,638.30 402.86,638.40 403.38,638.66 412.09,624.29 408.72,622.19 406.01,620.35 403.95,618.79 402.54,617.49 401.78,616.46 401.68,615.69 385.82,610.13 383.98,613.14 382.50,614.54 380.65,615.86 378.43,617.10 375.85,618.26 382.19,633.82 383.36,634.39 383.90,635.49 384.40,637.12 384.88,639.28">
        <request index="0"  response="000000000000000" foes="000000001100000" cont="0"/>
        <request index="1"  response="100000000000000" foes="111100011100000" cont="0"/>
        <request index="2"  response="100000010000000" foes="111100011100000" cont="0"/>
        <request index="3"  response="100011010000000" foes="110011011100000" cont="1"/>
        <request index="4"  response="000011000000000" foes="000011000000000" cont="0"/>
        <request index="5"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="6"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="7"  response="010111000001110" foes="010111000001110" cont="1"/>
        <request index="8"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="9"  response="000000010000000" foes="110000011111000" cont="0"/>
        <request index="10" response="100000010000000" foes="110000011111000" cont="0"/>
        <request index="11" response="100000010000110" foes="110000011100110" cont="1"/>
        <request index="12" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="13" response="000111000001110" foes="000111010001110" cont="0"/>
        <request index="14" response="000111001101110" foes="000111001101110" cont="1"/>
    </junction>
    <junction id="10" type="traffic_light" x="502.09" y="688.68" incLanes="-104_0 -104_1 -104_2 11_0 11_1 11_2 -108_0 -108_1 -108_2" intLanes=":10_0_0 :10_1_0 :10_1_1 :10_3_0 :10_3_1 :10_9_0 :10_6_0 :10_6_1 :10_8_0" shape="506.74,706.96 519.47,696.00 515.63,691.42 512.78,687.98 510.31,685.25 507.61,682.79 504.05,680.19 499.03,677.00 490.32,691.37 490.92,693.02 490.81,694.57 490.43,696.60 489.77,699.11 488.85,702.11 504.81,707.34 505.30,706.45 505.61,706.30 505.95,706.33 506.32,706.55">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="101" type="traffic_light" x="333.84" y="516.49" incLanes="109_0 109_1 109_2 -248_0 -248_1 -248_2 -234_0 -234_1 -234_2 102_0 102_1 102_2" intLanes=":101_0_0 :101_1_0 :101_1_1 :101_16_0 :101_4_0 :101_5_0 :101_5_1 :101_17_0 :101_8_0 :101_9_0 :101_9_1 :101_18_0 :101_12_0 :101_13_0 :101_13_1 :101_19_0" shape="347.26,519.47 340.12,504.26 339.03,504.53 338.58,504.43 338.18,504.19 337.84,503.80 337.56,503.26 321.98,509.53 321.33,511.20 320.08,512.18 318.20,513.26 315.71,514.44 312.60,515.71 318.67,531.38 319.64,531.19 319.92,531.31 320.06,531.58 320.06,532.00 319.93,532.56 335.94,537.64 337.59,532.94 339.33,528.91 341.17,525.54 343.10,522.85 345.13,520.82">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="103" type="traffic_light" x="580.54" y="779.81" incLanes="-255_0 -255_1 -255_2 -257_0 -257_1 -257_2 104_0 104_1 104_2 -249_0 -249_1 -249_2" intLanes=":103_0_0 :103_0_1 :103_16_0 :103_17_0 :103_4_0 :103_5_0 :103_5_1 :103_7_0 :103_8_0 :103_9_0 :103_9_1 :103_11_0 :103_12_0 :103_13_0 :103_14_0 :103_14_1" shape="600.01,785.59 597.70,768.95 596.71,768.90 596.45,768.71 596.36,768.41 596.43,767.99 596.66,767.46 581.85,759.54 579.91,762.24 578.96,762.87 578.02,763.02 577.09,762.68 576.17,761.86 563.44,772.82 563.95,773.71 563.93,774.06 563.73,774.34 563.35,774.56 562.78,774.72 566.01,791.21">
        <request index="0"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="2"  response="1110000000000000" foes="1110100011100000" cont="1"/>
        <request index="3"  response="1110000000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="1100000000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="1100000000001111" foes="1100111000001111" cont="0"/>
        <request index="6"  response="1100000000001111" foes="1100111000001111" cont="0"/>
        <request index="7"  response="0010000000001100" foes="0010111000001100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="1110000011111000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011111000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111010001100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111001111100" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111001111100" cont="0"/>
    </junction>
    <junction id="107" type="traffic_light" x="464.80" y="802.44" incLanes="-261_0 -261_1 -261_2 249_0 249_1 249_2 108_0 108_1 108_2 117_0 117_1 117_2" intLanes=":107_0_0 :107_1_0 :107_1_1 :107_16_0 :107_4_0 :107_5_0 :107_5_1 :107_7_0 :107_8_0 :107_9_0 :107_9_1 :107_17_0 :107_12_0 :107_13_0 :107_14_0 :107_14_1" shape="457.51,813.02 474.21,811.19 475.02,809.90 476.15,809.29 477.76,808.69 479.86,808.11 482.43,807.55 479.21,791.06 478.30,790.73 478.14,790.12 478.18,789.21 478.42,788.01 478.86,786.51 462.90,781.27 462.43,782.14 462.16,782.28 461.86,782.22 461.54,781.96 461.18,781.50 447.11,790.67 450.12,795.06 452.49,798.33 454.33,801.12 455.71,804.07 456.74,807.82">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="1100011000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="1100111000001111" foes="1100111000001111" cont="0"/>
        <request index="6"  response="1100111000001111" foes="1100111000001111" cont="0"/>
        <request index="7"  response="0010111000001110" foes="0010111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111000001110" foes="0000111010001110" cont="0"/>
        <request index="14" response="0000111000001110" foes="0000111001111110" cont="0"/>
        <request index="15" response="0000111000001110" foes="0000111001111110" cont="0"/>
    </junction>
    <junction id="114" type="traffic_light" x="494.05" y="304.00" incLanes="-267_0 -267_1 -267_2 -281_0 -281_1 -281_2 -265_0 -265_1 -265_2 115_0 115_1 115_2" intLanes=":114_0_0 :114_1_0 :114_1_1 :114_16_0 :114_4_0 :114_5_0 :114_5_1 :114_17_0 :114_8_0 :114_9_0 :114_9_1 :114_18_0 :114_12_0 :114_13_0 :114_13_1 :114_19_0" shape="501.49,315.37 506.86,299.46 503.46,297.50 502.07,296.01 500.90,294.20 499.94,292.05 499.19,289.57 482.86,293.53 482.86,294.61 482.63,294.99 482.24,295.25 481.69,295.41 480.99,295.45 480.80,312.25 481.85,312.48 482.15,312.75 482.32,313.12 482.34,313.60 482.22,314.19 498.31,319.02 499.24,316.71 499.75,315.97 500.30,315.50 500.88,315.30">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="16" type="traffic_light" x="446.11" y="463.77" incLanes="-115_0 -115_1 -115_2 -109_0 -109_1 -109_2 17_0 17_1 17_2" intLanes=":16_0_0 :16_0_1 :16_9_0 :16_3_0 :16_3_1 :16_5_0 :16_6_0 :16_7_0 :16_7_1" shape="455.81,460.67 439.72,455.85 437.56,457.77 435.15,459.23 431.85,461.00 427.67,463.10 422.60,465.53 429.74,480.74 430.67,480.48 430.93,480.57 431.05,480.82 431.04,481.22 430.89,481.77 446.74,487.34">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="2" type="traffic_light" x="403.27" y="707.97" incLanes="-117_0 -117_1 -117_2 3_0 3_1 3_2 -116_0 -116_1 -116_2" intLanes=":2_0_0 :2_1_0 :2_1_1 :2_3_0 :2_3_1 :2_9_0 :2_6_0 :2_6_1 :2_8_0" shape="403.61,723.89 417.69,714.72 415.81,712.03 414.29,710.05 413.08,708.38 412.13,706.61 411.38,704.34 410.78,701.16 394.15,703.55 393.62,705.50 392.81,706.94 391.64,708.71 390.11,710.78 388.22,713.18 401.26,723.77 402.08,723.09 402.48,723.02 402.87,723.13 403.25,723.42">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="21" type="dead_end" x="236.18" y="567.35" incLanes="22_0 22_1 22_2" intLanes="" shape="236.18,567.35 228.76,571.29 236.18,567.35"/>
    <junction id="224" type="traffic_light" x="89.69" y="885.62" incLanes="-595_0 -595_1 -595_2 225_0 225_1 225_2 -597_0 -597_1 -597_2 -601_0 -601_1 -601_2" intLanes=":224_0_0 :224_1_0 :224_1_1 :224_15_0 :224_4_0 :224_5_0 :224_16_0 :224_7_0 :224_8_0 :224_8_1 :224_17_0 :224_11_0 :224_12_0 :224_12_1 :224_18_0" shape="83.00,896.53 99.57,893.76 99.47,891.62 99.87,889.24 100.74,886.60 102.11,883.71 103.96,880.56 106.29,877.17 92.74,867.24 91.99,867.94 91.65,868.00 91.33,867.86 91.03,867.54 90.76,867.02 75.35,873.73 76.19,876.18 76.28,877.05 76.16,877.69 75.82,878.09 75.26,878.26 76.49,895.01 79.96,894.98 81.21,895.16 82.13,895.48 82.72,895.94">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="100000000000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="100001101000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001110" foes="100011100001110" cont="0"/>
        <request index="6"  response="011011100001110" foes="011011100001110" cont="1"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="000000001000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="10" response="100000001000110" foes="111000001100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="1"/>
    </junction>
    <junction id="226" type="traffic_light" x="199.67" y="568.49" incLanes="234_0 234_1 234_2 -395_0 -395_1 -395_2 -413_0 -413_1 -413_2 227_0 227_1 227_2" intLanes=":226_0_0 :226_0_1 :226_16_0 :226_17_0 :226_4_0 :226_5_0 :226_5_1 :226_7_0 :226_8_0 :226_9_0 :226_9_1 :226_11_0 :226_12_0 :226_13_0 :226_14_0 :226_14_1" shape="212.44,572.55 206.37,556.88 204.95,556.28 204.11,555.17 203.18,553.51 202.17,551.31 201.06,548.57 185.37,554.56 185.55,555.54 185.42,555.84 185.14,556.00 184.71,556.04 184.14,555.94 180.06,572.24 181.81,572.87 182.28,573.24 182.49,573.64 182.43,574.07 182.10,574.53 194.15,586.23 197.53,582.66 200.06,579.96 202.29,577.86 204.74,576.11 207.94,574.43">
        <request index="0"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="2"  response="1110000000000000" foes="1110100011100000" cont="1"/>
        <request index="3"  response="1110000000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="1100011000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="1100011000001111" foes="1100111000001111" cont="0"/>
        <request index="6"  response="1100011000001111" foes="1100111000001111" cont="0"/>
        <request index="7"  response="0010011000001100" foes="0010111000001100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="1110000000001000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000000001000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111010001100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111001111100" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111001111100" cont="0"/>
    </junction>
    <junction id="23" type="traffic_light" x="321.28" y="808.93" incLanes="116_0 116_1 116_2 24_0 24_1 24_2 -220_0 -220_1 -220_2" intLanes=":23_0_0 :23_0_1 :23_8_0 :23_3_0 :23_4_0 :23_5_0 :23_6_0 :23_6_1" shape="339.86,799.38 326.81,788.79 326.06,789.44 325.76,789.47 325.49,789.30 325.27,788.95 325.10,788.40 308.74,792.23 308.84,793.44 308.69,793.79 308.41,793.96 308.00,793.96 307.46,793.78 300.77,809.19 308.25,811.69 315.34,812.54 322.05,811.73 328.37,809.27 334.31,805.15">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="232" type="dead_end" x="43.26" y="667.60" incLanes="233_0 233_1 233_2" intLanes="" shape="43.26,667.60 45.84,675.60 43.26,667.60"/>
    <junction id="247" type="traffic_light" x="276.39" y="373.92" incLanes="248_0 248_1 248_2 -516_0 -516_1 -516_2 -524_0 -524_1 -524_2" intLanes=":247_0_0 :247_0_1 :247_9_0 :247_3_0 :247_3_1 :247_5_0 :247_6_0 :247_7_0 :247_7_1" shape="270.92,382.82 286.50,376.54 286.58,374.69 287.05,373.32 287.81,371.64 288.86,369.65 290.19,367.36 275.83,358.65 275.10,359.44 274.70,359.58 274.28,359.54 273.84,359.32 273.39,358.94 261.44,370.75 263.82,373.05 265.66,374.72 267.13,376.16 268.39,377.74 269.60,379.83">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="254" type="traffic_light" x="680.21" y="765.97" incLanes="-541_0 -541_1 -541_2 -529_0 -529_1 -529_2 -525_0 -525_1 -525_2 255_0 255_1 255_2 -531_0 -531_1 -531_2" intLanes=":254_0_0 :254_1_0 :254_1_1 :254_25_0 :254_26_0 :254_5_0 :254_6_0 :254_6_1 :254_27_0 :254_28_0 :254_10_0 :254_11_0 :254_12_0 :254_12_1 :254_14_0 :254_15_0 :254_16_0 :254_17_0 :254_17_1 :254_29_0 :254_20_0 :254_21_0 :254_22_0 :254_22_1 :254_30_0" shape="689.14,776.17 692.20,759.65 691.35,758.02 691.31,756.16 691.53,753.62 692.01,750.39 692.75,746.46 676.29,743.11 675.94,744.02 675.71,744.17 675.43,744.13 675.11,743.88 674.75,743.43 660.96,753.03 662.29,755.03 663.26,756.68 663.86,757.98 664.11,758.93 663.99,759.54 663.51,759.81 665.82,776.45 668.19,776.33 668.99,776.49 669.54,776.79 669.82,777.24 669.85,777.82 686.44,780.43 687.06,777.90 687.48,777.05 687.96,776.48 688.51,776.19">
        <request index="0"  response="0000000000011000011000000" foes="0000000000011000011000000" cont="0"/>
        <request index="1"  response="1111100000000000111000000" foes="1111110000111000111000000" cont="0"/>
        <request index="2"  response="1111100000000000111000000" foes="1111110000111000111000000" cont="0"/>
        <request index="3"  response="1110001110011001111000000" foes="1110001110111001111000000" cont="1"/>
        <request index="4"  response="1110001100000101111000000" foes="1110001100000101111000000" cont="1"/>
        <request index="5"  response="0000000000000000000000000" foes="0000001100000100000000000" cont="0"/>
        <request index="6"  response="0000000000000000000011000" foes="1000011100011100000011111" cont="0"/>
        <request index="7"  response="0000010000000000000011000" foes="1000011100011100000011111" cont="0"/>
        <request index="8"  response="0111010000000000000011000" foes="0111011100111100000011110" cont="1"/>
        <request index="9"  response="0110000000000000000011000" foes="0110000010111100000011000" cont="1"/>
        <request index="10" response="0110000000000000000000000" foes="0110000010000000000000000" cont="0"/>
        <request index="11" response="0110001100000001111110000" foes="0110001110000001111110000" cont="0"/>
        <request index="12" response="1110000000000001111001110" foes="1110011110000001111001111" cont="0"/>
        <request index="13" response="1110010000000001111001110" foes="1110011110000001111001111" cont="0"/>
        <request index="14" response="0001011100000001100001110" foes="0001011110000001100001110" cont="0"/>
        <request index="15" response="0001000000000000000000000" foes="0001000000000000000000000" cont="0"/>
        <request index="16" response="0111000000111111000000000" foes="0111000000111111000001000" cont="0"/>
        <request index="17" response="1111000000011000111100000" foes="1111000000111100111111000" cont="0"/>
        <request index="18" response="1111000000011000111100000" foes="1111000000111100111111000" cont="0"/>
        <request index="19" response="1111000000111000111000110" foes="1111000000111000111000110" cont="1"/>
        <request index="20" response="0000000000000000000000000" foes="0000000000000000000000110" cont="0"/>
        <request index="21" response="0000010000000000000000000" foes="0000011111100000100000110" cont="0"/>
        <request index="22" response="0000010000000000000001000" foes="0000011110011111100011110" cont="0"/>
        <request index="23" response="0000010000000000000011000" foes="0000011110011111100011110" cont="0"/>
        <request index="24" response="0000010000000000011011000" foes="0000011100011000011011110" cont="1"/>
    </junction>
    <junction id="256" type="traffic_light" x="627.99" y="691.00" incLanes="525_0 525_1 525_2 -553_0 -553_1 -553_2 -565_0 -565_1 -565_2 257_0 257_1 257_2" intLanes=":256_0_0 :256_1_0 :256_1_1 :256_16_0 :256_4_0 :256_5_0 :256_5_1 :256_17_0 :256_8_0 :256_9_0 :256_9_1 :256_18_0 :256_12_0 :256_13_0 :256_13_1 :256_19_0" shape="630.08,708.70 643.86,699.09 641.98,695.87 640.71,692.45 640.04,688.85 639.98,685.06 640.52,681.09 641.67,676.93 625.78,671.50 625.28,672.37 624.99,672.52 624.66,672.47 624.31,672.23 623.92,671.80 610.56,681.98 612.71,685.23 614.17,688.45 614.95,691.62 615.05,694.75 614.45,697.85 613.18,700.90 627.99,708.82 628.64,708.02 628.99,707.91 629.34,707.98 629.70,708.24">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="260" type="traffic_light" x="474.88" y="894.69" incLanes="-571_0 -571_1 -571_2 -573_0 -573_1 -573_2 261_0 261_1 261_2 -575_0 -575_1 -575_2" intLanes=":260_0_0 :260_1_0 :260_1_1 :260_14_0 :260_4_0 :260_5_0 :260_15_0 :260_7_0 :260_8_0 :260_8_1 :260_16_0 :260_11_0 :260_12_0 :260_17_0" shape="469.72,915.96 486.32,913.35 486.06,911.36 485.96,909.77 486.02,908.58 486.25,907.78 486.64,907.39 487.19,907.39 492.25,891.37 489.31,890.38 486.89,889.46 484.99,888.59 483.61,887.78 482.75,887.03 482.42,886.34 465.72,888.17 464.75,891.69 463.33,894.18 461.30,897.16 458.64,900.62 455.35,904.58 468.11,915.50 468.87,914.88 469.17,914.86 469.41,915.03 469.59,915.40">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001101000000" foes="11001101100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001110" foes="10011100001110" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000110" foes="11000001100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011101001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="264" type="priority" x="320.01" y="302.02" incLanes="265_0 265_1 265_2 516_0 516_1 516_2" intLanes=":264_0_0 :264_0_1 :264_2_0 :264_2_1" shape="324.71,310.47 324.90,293.68 321.83,293.87 319.02,294.52 316.47,295.64 314.17,297.22 312.13,299.26 310.34,301.76">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="266" type="traffic_light" x="657.28" y="359.04" incLanes="-577_0 -577_1 -577_2 267_0 267_1 267_2 -583_0 -583_1 -583_2" intLanes=":266_0_0 :266_1_0 :266_1_1 :266_3_0 :266_3_1 :266_9_0 :266_6_0 :266_6_1 :266_8_0" shape="652.53,381.73 669.10,378.98 667.28,370.78 664.71,363.71 661.41,357.77 657.36,352.96 652.57,349.28 647.05,346.72 641.68,362.64 642.06,363.88 641.60,365.12 640.70,366.75 639.35,368.80 637.57,371.25 651.00,381.35 651.70,380.69 651.98,380.65 652.21,380.81 652.39,381.17">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="280" type="traffic_light" x="454.49" y="141.26" incLanes="281_0 281_1 281_2 -587_0 -587_1 -587_2 -593_0 -593_1 -593_2" intLanes=":280_0_0 :280_1_0 :280_1_1 :280_3_0 :280_3_1 :280_9_0 :280_6_0 :280_6_1 :280_8_0" shape="448.25,151.16 464.58,147.19 463.84,144.09 463.73,142.95 463.85,141.83 464.25,140.55 464.98,138.92 449.89,131.55 449.19,132.30 448.66,132.56 447.99,132.75 447.20,132.87 446.29,132.91 446.40,149.71 447.27,149.87 447.61,150.07 447.89,150.35 448.10,150.72">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="37" type="traffic_light" x="188.13" y="751.20" incLanes="220_0 220_1 220_2 38_0 38_1 38_2 -221_0 -221_1 -221_2 -225_0 -225_1 -225_2" intLanes=":37_0_0 :37_1_0 :37_1_1 :37_16_0 :37_4_0 :37_5_0 :37_5_1 :37_17_0 :37_8_0 :37_9_0 :37_9_1 :37_18_0 :37_12_0 :37_13_0 :37_13_1 :37_19_0" shape="198.73,764.95 205.41,749.54 204.56,748.95 204.41,748.61 204.45,748.24 204.67,747.84 205.07,747.42 193.94,734.84 192.02,736.25 191.26,736.56 190.63,736.62 190.13,736.41 189.76,735.95 174.81,743.60 175.81,745.76 176.51,747.71 176.90,749.42 176.98,750.92 176.75,752.20 176.21,753.26 189.76,763.19 191.28,762.67 192.59,762.82 194.27,763.25 196.32,763.96">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="394" type="dead_end" x="169.28" y="488.81" incLanes="395_0 395_1 395_2" intLanes="" shape="169.28,488.81 161.43,491.80 169.28,488.81"/>
    <junction id="4" type="traffic_light" x="287.21" y="663.46" incLanes="-24_0 -24_1 -24_2 5_0 5_1 5_2 -102_0 -102_1 -102_2 -22_0 -22_1 -22_2 -80_0 -80_1 -80_2 -38_0 -38_1 -38_2" intLanes=":4_0_0 :4_1_0 :4_2_0 :4_2_1 :4_36_0 :4_37_0 :4_6_0 :4_7_0 :4_7_1 :4_9_0 :4_38_0 :4_39_0 :4_12_0 :4_13_0 :4_13_1 :4_15_0 :4_40_0 :4_41_0 :4_18_0 :4_19_0 :4_20_0 :4_20_1 :4_42_0 :4_43_0 :4_24_0 :4_25_0 :4_26_0 :4_26_1 :4_44_0 :4_45_0 :4_30_0 :4_31_0 :4_32_0 :4_33_0 :4_33_1 :4_46_0" shape="282.70,681.03 299.05,677.20 298.76,674.42 299.24,671.85 300.48,669.49 302.50,667.36 305.28,665.43 308.83,663.72 302.49,648.16 301.60,648.15 301.41,647.76 301.39,647.11 301.54,646.20 301.87,645.03 285.86,639.95 285.42,640.81 285.17,640.94 284.90,640.86 284.62,640.58 284.31,640.09 269.47,647.97 270.50,650.49 270.54,651.33 270.28,651.88 269.71,652.14 268.83,652.13 266.27,668.73 267.20,669.05 267.38,669.29 267.36,669.59 267.15,669.95 266.75,670.36 277.88,682.94 280.36,681.01 281.27,680.53 281.96,680.37 282.44,680.54">
        <request index="0"  response="000000000000000000000000000000000000" foes="000000000000000000000000000110000000" cont="0"/>
        <request index="1"  response="100000100000000000000000000000000000" foes="111111100000010000001000000110000000" cont="0"/>
        <request index="2"  response="100000010000000000010000000000000000" foes="111110011111110000111000011110000000" cont="0"/>
        <request index="3"  response="100000010000000000110000010000000000" foes="111110011111110000111000011110000000" cont="0"/>
        <request index="4"  response="100000010000001110110000110000000000" foes="111100011100001110111000111110000000" cont="1"/>
        <request index="5"  response="100000010000001100000000110000000000" foes="111000011100001100000110111110000000" cont="1"/>
        <request index="6"  response="000000000000001100000000000000000000" foes="000000000000001100000110000000000000" cont="0"/>
        <request index="7"  response="100000000000011100000000000000111111" foes="100000110000011100001110000000111111" cont="0"/>
        <request index="8"  response="100000000000011100000000000000111111" foes="100000110000011100001110000000111111" cont="0"/>
        <request index="9"  response="011110000000111100011000000000111100" foes="011110110000111100011110000000111100" cont="0"/>
        <request index="10" response="011100001110111100111000000000111100" foes="011100001110111100111110000000111100" cont="1"/>
        <request index="11" response="011100001100000010111000000000110000" foes="011100001100000010111110000000110000" cont="1"/>
        <request index="12" response="011000001100000010000000000000000000" foes="011000001100000010000000000000000000" cont="0"/>
        <request index="13" response="011000001100001110000000111111100000" foes="111000011100001110000000111111100000" cont="0"/>
        <request index="14" response="011000011100001110000000111111100000" foes="111000011100001110000000111111100000" cont="0"/>
        <request index="15" response="000000110000011110000000110110011110" foes="111000111100011110000000111110011110" cont="0"/>
        <request index="16" response="000110111100111110000000111000011100" foes="000110111100111110000000111000011100" cont="1"/>
        <request index="17" response="000100000010111110000000110000011100" foes="000100000010111110000000110000011100" cont="1"/>
        <request index="18" response="000000000000000000000000000000000000" foes="000000000010000000000000000000000000" cont="0"/>
        <request index="19" response="000000000000000000110000100000000000" foes="011100001110000000111111100000010000" cont="0"/>
        <request index="20" response="000000000000000000110000010000000000" foes="111100011110000000111110011111110000" cont="0"/>
        <request index="21" response="100000010000000000110000010000000000" foes="111100011110000000111110011111110000" cont="0"/>
        <request index="22" response="100000110000000000110000010000001110" foes="111100111110000000111000011110001110" cont="1"/>
        <request index="23" response="000000110000000000110000010000001100" foes="000010111110000000110000011000001100" cont="1"/>
        <request index="24" response="000000000000000000000000000000001100" foes="000010000000000000000000000000001100" cont="0"/>
        <request index="25" response="000000000000111111100000000000001100" foes="000010000000111111100000010000001100" cont="0"/>
        <request index="26" response="000000000000111110011000000000111100" foes="011110000000111110011111110000111100" cont="0"/>
        <request index="27" response="000000000000111110011000000000111100" foes="011110000000111110011111110000111100" cont="0"/>
        <request index="28" response="111000000000111100011110001110111100" foes="111110000000111100011110001110111100" cont="1"/>
        <request index="29" response="111000000000110000011000001110000010" foes="111110000000110000011000001110000010" cont="1"/>
        <request index="30" response="000000000000000000000000000000000010" foes="000000000000000000000000000000000010" cont="0"/>
        <request index="31" response="000000111111100000000000000000001110" foes="000000111111100000010000001000001110" cont="0"/>
        <request index="32" response="000000111100011110000000110000011110" foes="000000111100011110110000111000011110" cont="0"/>
        <request index="33" response="000000111100011110001000110000111110" foes="000000111100011110001111111000111110" cont="0"/>
        <request index="34" response="000000111100011110001000110000111110" foes="000000111100011110001111111000111110" cont="0"/>
        <request index="35" response="000000110000011100001110000110111110" foes="000000110000011100001110000110111110" cont="1"/>
    </junction>
    <junction id="412" type="dead_end" x="39.29" y="528.32" incLanes="413_0 413_1 413_2" intLanes="" shape="39.29,528.32 37.25,536.47 39.29,528.32"/>
    <junction id="523" type="dead_end" x="150.67" y="246.82" incLanes="524_0 524_1 524_2" intLanes="" shape="150.67,246.82 144.70,252.73 150.67,246.82"/>
    <junction id="528" type="dead_end" x="704.62" y="646.05" incLanes="529_0 529_1 529_2" intLanes="" shape="704.62,646.05 696.39,644.37 704.62,646.05"/>
    <junction id="530" type="dead_end" x="662.62" y="877.98" incLanes="531_0 531_1 531_2" intLanes="" shape="662.62,877.98 670.92,879.28 662.62,877.98"/>
    <junction id="540" type="dead_end" x="806.51" y="789.39" incLanes="541_0 541_1 541_2" intLanes="" shape="806.51,789.39 808.04,781.13 806.51,789.39"/>
    <junction id="552" type="priority" x="684.76" y="524.81" incLanes="577_0 577_1 577_2 553_0 553_1 553_2" intLanes=":552_0_0 :552_0_1 :552_2_0 :552_2_1" shape="692.70,521.35 676.13,524.10 692.03,529.53 692.94,526.58 693.11,525.50 693.12,524.41 692.98,523.09">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="564" type="dead_end" x="559.36" y="600.95" incLanes="565_0 565_1 565_2" intLanes="" shape="559.36,600.95 552.68,606.04 559.36,600.95"/>
    <junction id="570" type="dead_end" x="501.65" y="1064.83" incLanes="571_0 571_1 571_2" intLanes="" shape="501.65,1064.83 509.95,1063.52 501.65,1064.83"/>
    <junction id="572" type="dead_end" x="562.37" y="922.32" incLanes="573_0 573_1 573_2" intLanes="" shape="562.37,922.32 564.90,914.31 562.37,922.32"/>
    <junction id="574" type="dead_end" x="363.25" y="1025.02" incLanes="575_0 575_1 575_2" intLanes="" shape="363.25,1025.02 369.63,1030.48 363.25,1025.02"/>
    <junction id="582" type="dead_end" x="563.92" y="483.07" incLanes="583_0 583_1 583_2" intLanes="" shape="563.92,483.07 570.63,488.12 563.92,483.07"/>
    <junction id="586" type="dead_end" x="523.53" y="0.00" incLanes="587_0 587_1 587_2" intLanes="" shape="523.53,-0.00 515.98,-3.69 523.53,0.00"/>
    <junction id="592" type="dead_end" x="352.82" y="141.94" incLanes="593_0 593_1 593_2" intLanes="" shape="352.82,141.94 352.88,150.34 352.82,141.94"/>
    <junction id="594" type="dead_end" x="113.08" y="1025.55" incLanes="595_0 595_1 595_2" intLanes="" shape="113.08,1025.55 121.37,1024.17 113.08,1025.55"/>
    <junction id="596" type="dead_end" x="34.81" y="759.56" incLanes="597_0 597_1 597_2" intLanes="" shape="34.81,759.56 27.11,762.91 34.81,759.56"/>
    <junction id="600" type="dead_end" x="0.00" y="892.20" incLanes="601_0 601_1 601_2" intLanes="" shape="0.00,892.20 0.61,900.58 0.00,892.20"/>
    <junction id="79" type="traffic_light" x="130.88" y="639.36" incLanes="221_0 221_1 221_2 80_0 80_1 80_2 -227_0 -227_1 -227_2 -233_0 -233_1 -233_2" intLanes=":79_0_0 :79_1_0 :79_1_1 :79_3_0 :79_4_0 :79_5_0 :79_5_1 :79_16_0 :79_8_0 :79_9_0 :79_10_0 :79_10_1 :79_12_0 :79_13_0 :79_13_1 :79_17_0" shape="131.81,659.60 146.76,651.95 146.47,650.99 146.57,650.69 146.83,650.50 147.25,650.43 147.83,650.47 150.38,633.87 149.35,633.52 149.12,633.26 149.10,632.94 149.27,632.55 149.63,632.10 137.58,620.40 134.26,624.00 131.81,626.81 129.67,629.03 127.30,630.86 124.13,632.51 119.60,634.17 124.75,650.16 126.38,650.94 127.47,652.21 128.73,654.08 130.18,656.55">
        <request index="0"  response="0000110001100000" foes="0000110001100000" cont="0"/>
        <request index="1"  response="1111110011100000" foes="1111110011100000" cont="0"/>
        <request index="2"  response="1111110011100000" foes="1111110011100000" cont="0"/>
        <request index="3"  response="1110001011100000" foes="1110001011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011100000" foes="1110000011101000" cont="0"/>
        <request index="10" response="1110000011100000" foes="1110000011100111" cont="0"/>
        <request index="11" response="1110000011100000" foes="1110000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>

    <junction id=":1_15_0" type="internal" x="392.29" y="638.20" incLanes=":1_3_0 -17_1 -17_2" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_9_1 :1_13_0 :1_14_0"/>
    <junction id=":1_16_0" type="internal" x="402.72" y="629.91" incLanes=":1_7_0 -5_1 -5_2" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_9_0 :1_9_1 :1_11_0 :1_12_0 :1_13_0"/>
    <junction id=":1_17_0" type="internal" x="393.59" y="616.72" incLanes=":1_11_0 -3_1 -3_2" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_5_1 :1_7_0 :1_13_0 :1_14_0"/>
    <junction id=":1_18_0" type="internal" x="385.95" y="623.50" incLanes=":1_14_0 -11_1 -11_2" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_9_0 :1_9_1 :1_11_0"/>
    <junction id=":10_9_0" type="internal" x="498.07" y="685.36" incLanes=":10_5_0 -104_1 -104_2" intLanes=":10_1_0 :10_1_1 :10_8_0"/>
    <junction id=":101_16_0" type="internal" x="338.92" y="514.90" incLanes=":101_3_0 -234_1 -234_2" intLanes=":101_5_0 :101_5_1 :101_7_0 :101_8_0 :101_9_0 :101_9_1 :101_13_0 :101_13_1 :101_15_0"/>
    <junction id=":101_17_0" type="internal" x="331.90" y="510.17" incLanes=":101_7_0 102_1 102_2" intLanes=":101_1_0 :101_1_1 :101_3_0 :101_9_0 :101_9_1 :101_11_0 :101_12_0 :101_13_0 :101_13_1"/>
    <junction id=":101_18_0" type="internal" x="317.97" y="521.63" incLanes=":101_11_0 109_1 109_2" intLanes=":101_0_0 :101_1_0 :101_1_1 :101_5_0 :101_5_1 :101_7_0 :101_13_0 :101_13_1 :101_15_0"/>
    <junction id=":101_19_0" type="internal" x="330.45" y="524.61" incLanes=":101_15_0 -248_1 -248_2" intLanes=":101_1_0 :101_1_1 :101_3_0 :101_4_0 :101_5_0 :101_5_1 :101_9_0 :101_9_1 :101_11_0"/>
    <junction id=":103_16_0" type="internal" x="593.47" y="779.06" incLanes=":103_2_0 -249_1 -249_2" intLanes=":103_5_0 :103_5_1 :103_7_0 :103_11_0 :103_12_0 :103_13_0 :103_14_0 :103_14_1"/>
    <junction id=":103_17_0" type="internal" x="596.03" y="778.62" incLanes=":103_3_0 -249_1 -249_2" intLanes=":103_5_0 :103_5_1 :103_7_0 :103_8_0 :103_9_0 :103_9_1 :103_13_0 :103_14_0 :103_14_1"/>
    <junction id=":107_16_0" type="internal" x="464.73" y="808.05" incLanes=":107_3_0 108_1 108_2" intLanes=":107_5_0 :107_5_1 :107_7_0 :107_8_0 :107_9_0 :107_9_1 :107_13_0 :107_14_0 :107_14_1"/>
    <junction id=":107_17_0" type="internal" x="470.55" y="787.46" incLanes=":107_11_0 -261_1 -261_2" intLanes=":107_0_0 :107_1_0 :107_1_1 :107_5_0 :107_5_1 :107_7_0 :107_13_0 :107_14_0 :107_14_1"/>
    <junction id=":114_16_0" type="internal" x="499.34" y="306.81" incLanes=":114_3_0 -265_1 -265_2" intLanes=":114_5_0 :114_5_1 :114_7_0 :114_8_0 :114_9_0 :114_9_1 :114_13_0 :114_13_1 :114_15_0"/>
    <junction id=":114_17_0" type="internal" x="493.10" y="296.76" incLanes=":114_7_0 115_1 115_2" intLanes=":114_1_0 :114_1_1 :114_3_0 :114_9_0 :114_9_1 :114_11_0 :114_12_0 :114_13_0 :114_13_1"/>
    <junction id=":114_18_0" type="internal" x="485.88" y="303.02" incLanes=":114_11_0 -267_1 -267_2" intLanes=":114_0_0 :114_1_0 :114_1_1 :114_5_0 :114_5_1 :114_7_0 :114_13_0 :114_13_1 :114_15_0"/>
    <junction id=":114_19_0" type="internal" x="490.83" y="311.32" incLanes=":114_15_0 -281_1 -281_2" intLanes=":114_1_0 :114_1_1 :114_3_0 :114_4_0 :114_5_0 :114_5_1 :114_9_0 :114_9_1 :114_11_0"/>
    <junction id=":16_9_0" type="internal" x="447.65" y="461.32" incLanes=":16_2_0 17_1 17_2" intLanes=":16_5_0 :16_7_0 :16_7_1"/>
    <junction id=":2_9_0" type="internal" x="403.91" y="705.06" incLanes=":2_5_0 -117_1 -117_2" intLanes=":2_1_0 :2_1_1 :2_8_0"/>
    <junction id=":224_15_0" type="internal" x="89.62" y="891.18" incLanes=":224_3_0 -597_1 -597_2" intLanes=":224_5_0 :224_6_0 :224_7_0 :224_8_0 :224_8_1 :224_12_0 :224_12_1 :224_14_0"/>
    <junction id=":224_16_0" type="internal" x="94.84" y="879.04" incLanes=":224_6_0 -601_1 -601_2" intLanes=":224_1_0 :224_1_1 :224_3_0 :224_8_0 :224_8_1 :224_10_0 :224_11_0 :224_12_0 :224_12_1"/>
    <junction id=":224_17_0" type="internal" x="86.09" y="874.98" incLanes=":224_10_0 -595_1 -595_2" intLanes=":224_0_0 :224_1_0 :224_1_1 :224_5_0 :224_6_0 :224_12_0 :224_12_1 :224_14_0"/>
    <junction id=":224_18_0" type="internal" x="78.99" y="885.13" incLanes=":224_14_0 225_1 225_2" intLanes=":224_1_0 :224_1_1 :224_3_0 :224_4_0 :224_5_0 :224_8_0 :224_8_1 :224_10_0"/>
    <junction id=":226_16_0" type="internal" x="203.35" y="568.31" incLanes=":226_2_0 227_1 227_2" intLanes=":226_5_0 :226_5_1 :226_7_0 :226_11_0 :226_12_0 :226_13_0 :226_14_0 :226_14_1"/>
    <junction id=":226_17_0" type="internal" x="207.26" y="566.59" incLanes=":226_3_0 227_1 227_2" intLanes=":226_5_0 :226_5_1 :226_7_0 :226_8_0 :226_9_0 :226_9_1 :226_13_0 :226_14_0 :226_14_1"/>
    <junction id=":23_8_0" type="internal" x="329.15" y="799.38" incLanes=":23_2_0 -220_1 -220_2" intLanes=":23_4_0 :23_6_0 :23_6_1"/>
    <junction id=":247_9_0" type="internal" x="276.62" y="377.23" incLanes=":247_2_0 -524_1 -524_2" intLanes=":247_5_0 :247_7_0 :247_7_1"/>
    <junction id=":254_25_0" type="internal" x="685.19" y="767.94" incLanes=":254_3_0 255_1 255_2" intLanes=":254_6_0 :254_6_1 :254_8_0 :254_9_0 :254_12_0 :254_12_1 :254_14_0 :254_15_0 :254_16_0 :254_17_0 :254_17_1 :254_21_0 :254_22_0 :254_22_1 :254_24_0"/>
    <junction id=":254_26_0" type="internal" x="688.06" y="768.37" incLanes=":254_4_0 255_1 255_2" intLanes=":254_6_0 :254_6_1 :254_8_0 :254_9_0 :254_10_0 :254_11_0 :254_16_0 :254_17_0 :254_17_1 :254_22_0 :254_22_1 :254_24_0"/>
    <junction id=":254_27_0" type="internal" x="684.26" y="751.08" incLanes=":254_8_0 -531_1 -531_2" intLanes=":254_1_0 :254_1_1 :254_3_0 :254_4_0 :254_11_0 :254_12_0 :254_12_1 :254_14_0 :254_17_0 :254_17_1 :254_19_0 :254_20_0 :254_21_0 :254_22_0 :254_22_1"/>
    <junction id=":254_28_0" type="internal" x="684.87" y="747.66" incLanes=":254_9_0 -531_1 -531_2" intLanes=":254_3_0 :254_4_0 :254_11_0 :254_12_0 :254_12_1 :254_14_0 :254_15_0 :254_16_0 :254_21_0 :254_22_0 :254_22_1"/>
    <junction id=":254_29_0" type="internal" x="669.93" y="766.46" incLanes=":254_19_0 -541_1 -541_2" intLanes=":254_0_0 :254_1_0 :254_1_1 :254_6_0 :254_6_1 :254_8_0 :254_12_0 :254_12_1 :254_14_0 :254_21_0 :254_22_0 :254_22_1 :254_24_0"/>
    <junction id=":254_30_0" type="internal" x="678.42" y="772.43" incLanes=":254_24_0 -529_1 -529_2" intLanes=":254_1_0 :254_1_1 :254_3_0 :254_4_0 :254_5_0 :254_6_0 :254_6_1 :254_11_0 :254_12_0 :254_12_1 :254_17_0 :254_17_1 :254_19_0"/>
    <junction id=":256_16_0" type="internal" x="633.27" y="700.34" incLanes=":256_3_0 -565_1 -565_2" intLanes=":256_5_0 :256_5_1 :256_7_0 :256_8_0 :256_9_0 :256_9_1 :256_13_0 :256_13_1 :256_15_0"/>
    <junction id=":256_17_0" type="internal" x="633.39" y="677.85" incLanes=":256_7_0 257_1 257_2" intLanes=":256_1_0 :256_1_1 :256_3_0 :256_9_0 :256_9_1 :256_11_0 :256_12_0 :256_13_0 :256_13_1"/>
    <junction id=":256_18_0" type="internal" x="622.56" y="682.66" incLanes=":256_11_0 525_1 525_2" intLanes=":256_0_0 :256_1_0 :256_1_1 :256_5_0 :256_5_1 :256_7_0 :256_13_0 :256_13_1 :256_15_0"/>
    <junction id=":256_19_0" type="internal" x="622.01" y="700.18" incLanes=":256_15_0 -553_1 -553_2" intLanes=":256_1_0 :256_1_1 :256_3_0 :256_4_0 :256_5_0 :256_5_1 :256_9_0 :256_9_1 :256_11_0"/>
    <junction id=":260_14_0" type="internal" x="476.22" y="908.45" incLanes=":260_3_0 261_1 261_2" intLanes=":260_5_0 :260_6_0 :260_7_0 :260_8_0 :260_8_1 :260_12_0 :260_13_0"/>
    <junction id=":260_15_0" type="internal" x="486.33" y="899.77" incLanes=":260_6_0 -575_1 -575_2" intLanes=":260_1_0 :260_1_1 :260_3_0 :260_8_0 :260_8_1 :260_10_0 :260_11_0 :260_12_0"/>
    <junction id=":260_16_0" type="internal" x="475.36" y="890.06" incLanes=":260_10_0 -571_1 -571_2" intLanes=":260_0_0 :260_1_0 :260_1_1 :260_5_0 :260_6_0 :260_12_0 :260_13_0"/>
    <junction id=":260_17_0" type="internal" x="465.72" y="905.20" incLanes=":260_13_0 -573_1" intLanes=":260_1_0 :260_1_1 :260_3_0 :260_4_0 :260_5_0 :260_8_0 :260_8_1 :260_10_0"/>
    <junction id=":266_9_0" type="internal" x="651.51" y="357.63" incLanes=":266_5_0 -577_1 -577_2" intLanes=":266_1_0 :266_1_1 :266_8_0"/>
    <junction id=":280_9_0" type="internal" x="456.82" y="138.97" incLanes=":280_5_0 281_1 281_2" intLanes=":280_1_0 :280_1_1 :280_8_0"/>
    <junction id=":37_16_0" type="internal" x="196.62" y="755.79" incLanes=":37_3_0 -221_1 -221_2" intLanes=":37_5_0 :37_5_1 :37_7_0 :37_8_0 :37_9_0 :37_9_1 :37_13_0 :37_13_1 :37_15_0"/>
    <junction id=":37_17_0" type="internal" x="195.43" y="745.85" incLanes=":37_7_0 -225_1 -225_2" intLanes=":37_1_0 :37_1_1 :37_3_0 :37_9_0 :37_9_1 :37_11_0 :37_12_0 :37_13_0 :37_13_1"/>
    <junction id=":37_18_0" type="internal" x="185.82" y="744.23" incLanes=":37_11_0 220_1 220_2" intLanes=":37_0_0 :37_1_0 :37_1_1 :37_5_0 :37_5_1 :37_7_0 :37_13_0 :37_13_1 :37_15_0"/>
    <junction id=":37_19_0" type="internal" x="184.48" y="754.82" incLanes=":37_15_0 38_1 38_2" intLanes=":37_1_0 :37_1_1 :37_3_0 :37_4_0 :37_5_0 :37_5_1 :37_9_0 :37_9_1 :37_11_0"/>
    <junction id=":4_36_0" type="internal" x="288.25" y="672.83" incLanes=":4_4_0 -22_1 -22_2" intLanes=":4_7_0 :4_7_1 :4_9_0 :4_10_0 :4_11_0 :4_15_0 :4_16_0 :4_17_0 :4_18_0 :4_19_0 :4_20_0 :4_20_1 :4_25_0 :4_26_0 :4_26_1 :4_28_0 :4_32_0 :4_33_0 :4_33_1 :4_35_0"/>
    <junction id=":4_37_0" type="internal" x="289.09" y="675.88" incLanes=":4_5_0 -22_1 -22_2" intLanes=":4_7_0 :4_7_1 :4_9_0 :4_10_0 :4_11_0 :4_12_0 :4_13_0 :4_13_1 :4_19_0 :4_20_0 :4_20_1 :4_26_0 :4_26_1 :4_28_0 :4_33_0 :4_33_1 :4_35_0"/>
    <junction id=":4_38_0" type="internal" x="299.77" y="658.97" incLanes=":4_10_0 -80_1 -80_2" intLanes=":4_2_0 :4_2_1 :4_4_0 :4_5_0 :4_13_0 :4_13_1 :4_15_0 :4_16_0 :4_17_0 :4_20_0 :4_20_1 :4_22_0 :4_23_0 :4_24_0 :4_25_0 :4_26_0 :4_26_1 :4_31_0 :4_32_0 :4_33_0 :4_33_1"/>
    <junction id=":4_39_0" type="internal" x="302.78" y="657.90" incLanes=":4_11_0 -80_1 -80_2" intLanes=":4_4_0 :4_5_0 :4_13_0 :4_13_1 :4_15_0 :4_16_0 :4_17_0 :4_18_0 :4_19_0 :4_25_0 :4_26_0 :4_26_1 :4_32_0 :4_33_0 :4_33_1"/>
    <junction id=":4_40_0" type="internal" x="290.22" y="653.30" incLanes=":4_16_0 -38_1" intLanes=":4_1_0 :4_2_0 :4_2_1 :4_4_0 :4_9_0 :4_10_0 :4_11_0 :4_19_0 :4_20_0 :4_20_1 :4_22_0 :4_23_0 :4_26_0 :4_26_1 :4_28_0 :4_29_0 :4_30_0 :4_31_0 :4_32_0"/>
    <junction id=":4_41_0" type="internal" x="293.06" y="646.73" incLanes=":4_17_0 -38_1" intLanes=":4_2_0 :4_2_1 :4_4_0 :4_10_0 :4_11_0 :4_19_0 :4_20_0 :4_20_1 :4_22_0 :4_23_0 :4_24_0 :4_25_0 :4_31_0 :4_32_0"/>
    <junction id=":4_42_0" type="internal" x="280.55" y="649.14" incLanes=":4_22_0 -24_1 -24_2" intLanes=":4_0_0 :4_1_0 :4_2_0 :4_2_1 :4_7_0 :4_7_1 :4_9_0 :4_10_0 :4_15_0 :4_16_0 :4_17_0 :4_25_0 :4_26_0 :4_26_1 :4_28_0 :4_29_0 :4_32_0 :4_33_0 :4_33_1 :4_35_0"/>
    <junction id=":4_43_0" type="internal" x="279.46" y="647.05" incLanes=":4_23_0 -24_1 -24_2" intLanes=":4_1_0 :4_2_0 :4_2_1 :4_9_0 :4_10_0 :4_16_0 :4_17_0 :4_25_0 :4_26_0 :4_26_1 :4_28_0 :4_29_0 :4_30_0 :4_31_0"/>
    <junction id=":4_44_0" type="internal" x="272.18" y="660.00" incLanes=":4_28_0 5_1 5_2" intLanes=":4_2_0 :4_2_1 :4_4_0 :4_5_0 :4_6_0 :4_7_0 :4_7_1 :4_9_0 :4_13_0 :4_13_1 :4_15_0 :4_16_0 :4_20_0 :4_20_1 :4_22_0 :4_23_0 :4_31_0 :4_32_0 :4_33_0 :4_33_1 :4_35_0"/>
    <junction id=":4_45_0" type="internal" x="270.24" y="659.83" incLanes=":4_29_0 5_1 5_2" intLanes=":4_0_0 :4_1_0 :4_7_0 :4_7_1 :4_9_0 :4_15_0 :4_16_0 :4_22_0 :4_23_0 :4_31_0 :4_32_0 :4_33_0 :4_33_1 :4_35_0"/>
    <junction id=":4_46_0" type="internal" x="274.17" y="673.52" incLanes=":4_35_0 -102_1 -102_2" intLanes=":4_1_0 :4_2_0 :4_2_1 :4_4_0 :4_5_0 :4_6_0 :4_7_0 :4_7_1 :4_13_0 :4_13_1 :4_15_0 :4_20_0 :4_20_1 :4_22_0 :4_28_0 :4_29_0"/>
    <junction id=":79_16_0" type="internal" x="145.21" y="642.37" incLanes=":79_7_0 -233_1 -233_2" intLanes=":79_1_0 :79_1_1 :79_3_0 :79_9_0 :79_10_0 :79_10_1 :79_12_0 :79_13_0 :79_13_1"/>
    <junction id=":79_17_0" type="internal" x="125.39" y="640.41" incLanes=":79_15_0 80_1 80_2" intLanes=":79_1_0 :79_1_1 :79_3_0 :79_4_0 :79_5_0 :79_5_1 :79_9_0 :79_10_0 :79_10_1"/>

    <connection from="-102" to="-5" fromLane="1" toLane="1" via=":4_12_0" tl="4" linkIndex="12" dir="r" state="o"/>
    <connection from="-102" to="24" fromLane="1" toLane="1" via=":4_13_0" tl="4" linkIndex="13" dir="R" state="o"/>
    <connection from="-102" to="24" fromLane="2" toLane="2" via=":4_13_1" tl="4" linkIndex="14" dir="R" state="o"/>
    <connection from="-102" to="38" fromLane="2" toLane="2" via=":4_15_0" tl="4" linkIndex="15" dir="s" state="o"/>
    <connection from="-102" to="80" fromLane="2" toLane="2" via=":4_16_0" tl="4" linkIndex="16" dir="L" state="o"/>
    <connection from="-102" to="22" fromLane="2" toLane="2" via=":4_17_0" tl="4" linkIndex="17" dir="l" state="o"/>
    <connection from="-104" to="108" fromLane="1" toLane="1" via=":10_0_0" tl="10" linkIndex="0" dir="r" state="O"/>
    <connection from="-104" to="-11" fromLane="1" toLane="1" via=":10_1_0" tl="10" linkIndex="1" dir="s" state="O"/>
    <connection from="-104" to="-11" fromLane="2" toLane="2" via=":10_1_1" tl="10" linkIndex="2" dir="s" state="O"/>
    <connection from="-108" to="-11" fromLane="1" toLane="1" via=":10_6_0" tl="10" linkIndex="6" dir="r" state="o"/>
    <connection from="-108" to="-11" fromLane="2" toLane="2" via=":10_6_1" tl="10" linkIndex="7" dir="r" state="o"/>
    <connection from="-108" to="104" fromLane="2" toLane="2" via=":10_8_0" tl="10" linkIndex="8" dir="l" state="o"/>
    <connection from="-109" to="115" fromLane="1" toLane="1" via=":16_3_0" tl="16" linkIndex="3" dir="r" state="o"/>
    <connection from="-109" to="115" fromLane="2" toLane="2" via=":16_3_1" tl="16" linkIndex="4" dir="r" state="o"/>
    <connection from="-109" to="-17" fromLane="2" toLane="2" via=":16_5_0" tl="16" linkIndex="5" dir="l" state="o"/>
    <connection from="-11" to="3" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-11" to="5" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="R" state="o"/>
    <connection from="-11" to="5" fromLane="2" toLane="2" via=":1_5_1" tl="1" linkIndex="6" dir="R" state="o"/>
    <connection from="-11" to="17" fromLane="2" toLane="2" via=":1_7_0" tl="1" linkIndex="7" dir="l" state="o"/>
    <connection from="-115" to="-17" fromLane="1" toLane="1" via=":16_0_0" tl="16" linkIndex="0" dir="s" state="O"/>
    <connection from="-115" to="-17" fromLane="2" toLane="2" via=":16_0_1" tl="16" linkIndex="1" dir="s" state="O"/>
    <connection from="-115" to="109" fromLane="2" toLane="2" via=":16_2_0" tl="16" linkIndex="2" dir="l" state="o"/>
    <connection from="-116" to="-3" fromLane="1" toLane="1" via=":2_6_0" tl="2" linkIndex="6" dir="r" state="o"/>
    <connection from="-116" to="-3" fromLane="2" toLane="2" via=":2_6_1" tl="2" linkIndex="7" dir="r" state="o"/>
    <connection from="-116" to="117" fromLane="2" toLane="2" via=":2_8_0" tl="2" linkIndex="8" dir="l" state="o"/>
    <connection from="-117" to="116" fromLane="1" toLane="1" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="O"/>
    <connection from="-117" to="-3" fromLane="1" toLane="1" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="O"/>
    <connection from="-117" to="-3" fromLane="2" toLane="2" via=":2_1_1" tl="2" linkIndex="2" dir="s" state="O"/>
    <connection from="-17" to="11" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="r" state="O"/>
    <connection from="-17" to="3" fromLane="1" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="s" state="O"/>
    <connection from="-17" to="3" fromLane="2" toLane="2" via=":1_9_1" tl="1" linkIndex="10" dir="s" state="O"/>
    <connection from="-17" to="5" fromLane="2" toLane="2" via=":1_11_0" tl="1" linkIndex="11" dir="l" state="o"/>
    <connection from="-22" to="102" fromLane="1" toLane="1" via=":4_18_0" tl="4" linkIndex="18" dir="r" state="O"/>
    <connection from="-22" to="-5" fromLane="1" toLane="1" via=":4_19_0" tl="4" linkIndex="19" dir="R" state="O"/>
    <connection from="-22" to="24" fromLane="1" toLane="1" via=":4_20_0" tl="4" linkIndex="20" dir="s" state="O"/>
    <connection from="-22" to="24" fromLane="2" toLane="2" via=":4_20_1" tl="4" linkIndex="21" dir="s" state="O"/>
    <connection from="-22" to="38" fromLane="2" toLane="2" via=":4_22_0" tl="4" linkIndex="22" dir="L" state="o"/>
    <connection from="-22" to="80" fromLane="2" toLane="2" via=":4_23_0" tl="4" linkIndex="23" dir="l" state="o"/>
    <connection from="-220" to="-24" fromLane="1" toLane="1" via=":23_5_0" tl="23" linkIndex="5" dir="r" state="O"/>
    <connection from="-220" to="-116" fromLane="1" toLane="1" via=":23_6_0" tl="23" linkIndex="6" dir="R" state="O"/>
    <connection from="-220" to="-116" fromLane="2" toLane="2" via=":23_6_1" tl="23" linkIndex="7" dir="R" state="O"/>
    <connection from="-221" to="-38" fromLane="1" toLane="1" via=":37_8_0" tl="37" linkIndex="8" dir="r" state="o"/>
    <connection from="-221" to="-220" fromLane="1" toLane="1" via=":37_9_0" tl="37" linkIndex="9" dir="s" state="o"/>
    <connection from="-221" to="-220" fromLane="2" toLane="2" via=":37_9_1" tl="37" linkIndex="10" dir="s" state="o"/>
    <connection from="-221" to="225" fromLane="2" toLane="2" via=":37_11_0" tl="37" linkIndex="11" dir="l" state="o"/>
    <connection from="-225" to="221" fromLane="1" toLane="1" via=":37_12_0" tl="37" linkIndex="12" dir="r" state="O"/>
    <connection from="-225" to="-38" fromLane="1" toLane="1" via=":37_13_0" tl="37" linkIndex="13" dir="s" state="O"/>
    <connection from="-225" to="-38" fromLane="2" toLane="2" via=":37_13_1" tl="37" linkIndex="14" dir="s" state="O"/>
    <connection from="-225" to="-220" fromLane="2" toLane="2" via=":37_15_0" tl="37" linkIndex="15" dir="l" state="o"/>
    <connection from="-227" to="-80" fromLane="1" toLane="1" via=":79_8_0" tl="79" linkIndex="8" dir="r" state="o"/>
    <connection from="-227" to="-221" fromLane="1" toLane="2" via=":79_9_0" tl="79" linkIndex="9" dir="R" state="o"/>
    <connection from="-227" to="233" fromLane="1" toLane="1" via=":79_10_0" tl="79" linkIndex="10" dir="s" state="o"/>
    <connection from="-227" to="233" fromLane="2" toLane="2" via=":79_10_1" tl="79" linkIndex="11" dir="s" state="o"/>
    <connection from="-233" to="227" fromLane="1" toLane="1" via=":79_12_0" tl="79" linkIndex="12" dir="R" state="O"/>
    <connection from="-233" to="-80" fromLane="1" toLane="1" via=":79_13_0" tl="79" linkIndex="13" dir="s" state="O"/>
    <connection from="-233" to="-80" fromLane="2" toLane="2" via=":79_13_1" tl="79" linkIndex="14" dir="s" state="O"/>
    <connection from="-233" to="-221" fromLane="2" toLane="2" via=":79_15_0" tl="79" linkIndex="15" dir="l" state="o"/>
    <connection from="-234" to="248" fromLane="1" toLane="1" via=":101_8_0" tl="101" linkIndex="8" dir="r" state="O"/>
    <connection from="-234" to="-109" fromLane="1" toLane="1" via=":101_9_0" tl="101" linkIndex="9" dir="s" state="O"/>
    <connection from="-234" to="-109" fromLane="2" toLane="2" via=":101_9_1" tl="101" linkIndex="10" dir="s" state="O"/>
    <connection from="-234" to="-102" fromLane="2" toLane="2" via=":101_11_0" tl="101" linkIndex="11" dir="l" state="o"/>
    <connection from="-24" to="38" fromLane="1" toLane="1" via=":4_0_0" tl="4" linkIndex="0" dir="r" state="O"/>
    <connection from="-24" to="80" fromLane="1" toLane="1" via=":4_1_0" tl="4" linkIndex="1" dir="R" state="O"/>
    <connection from="-24" to="22" fromLane="1" toLane="1" via=":4_2_0" tl="4" linkIndex="2" dir="s" state="O"/>
    <connection from="-24" to="22" fromLane="2" toLane="2" via=":4_2_1" tl="4" linkIndex="3" dir="s" state="O"/>
    <connection from="-24" to="102" fromLane="2" toLane="2" via=":4_4_0" tl="4" linkIndex="4" dir="L" state="o"/>
    <connection from="-24" to="-5" fromLane="2" toLane="2" via=":4_5_0" tl="4" linkIndex="5" dir="l" state="o"/>
    <connection from="-248" to="-109" fromLane="1" toLane="1" via=":101_4_0" tl="101" linkIndex="4" dir="r" state="o"/>
    <connection from="-248" to="-102" fromLane="1" toLane="1" via=":101_5_0" tl="101" linkIndex="5" dir="s" state="o"/>
    <connection from="-248" to="-102" fromLane="2" toLane="2" via=":101_5_1" tl="101" linkIndex="6" dir="s" state="o"/>
    <connection from="-248" to="234" fromLane="2" toLane="2" via=":101_7_0" tl="101" linkIndex="7" dir="l" state="o"/>
    <connection from="-249" to="-104" fromLane="1" toLane="1" via=":103_12_0" tl="103" linkIndex="12" dir="r" state="O"/>
    <connection from="-249" to="257" fromLane="1" toLane="2" via=":103_13_0" tl="103" linkIndex="13" dir="R" state="O"/>
    <connection from="-249" to="255" fromLane="1" toLane="1" via=":103_14_0" tl="103" linkIndex="14" dir="s" state="O"/>
    <connection from="-249" to="255" fromLane="2" toLane="2" via=":103_14_1" tl="103" linkIndex="15" dir="s" state="O"/>
    <connection from="-255" to="249" fromLane="1" toLane="1" via=":103_0_0" tl="103" linkIndex="0" dir="s" state="O"/>
    <connection from="-255" to="249" fromLane="2" toLane="2" via=":103_0_1" tl="103" linkIndex="1" dir="s" state="O"/>
    <connection from="-255" to="-104" fromLane="2" toLane="2" via=":103_2_0" tl="103" linkIndex="2" dir="L" state="o"/>
    <connection from="-255" to="257" fromLane="2" toLane="2" via=":103_3_0" tl="103" linkIndex="3" dir="l" state="o"/>
    <connection from="-257" to="255" fromLane="1" toLane="1" via=":103_4_0" tl="103" linkIndex="4" dir="r" state="o"/>
    <connection from="-257" to="249" fromLane="1" toLane="1" via=":103_5_0" tl="103" linkIndex="5" dir="L" state="o"/>
    <connection from="-257" to="249" fromLane="2" toLane="2" via=":103_5_1" tl="103" linkIndex="6" dir="L" state="o"/>
    <connection from="-257" to="-104" fromLane="2" toLane="2" via=":103_7_0" tl="103" linkIndex="7" dir="l" state="o"/>
    <connection from="-261" to="-117" fromLane="1" toLane="1" via=":107_0_0" tl="107" linkIndex="0" dir="R" state="O"/>
    <connection from="-261" to="-108" fromLane="1" toLane="1" via=":107_1_0" tl="107" linkIndex="1" dir="s" state="O"/>
    <connection from="-261" to="-108" fromLane="2" toLane="2" via=":107_1_1" tl="107" linkIndex="2" dir="s" state="O"/>
    <connection from="-261" to="-249" fromLane="2" toLane="2" via=":107_3_0" tl="107" linkIndex="3" dir="l" state="o"/>
    <connection from="-265" to="281" fromLane="1" toLane="1" via=":114_8_0" tl="114" linkIndex="8" dir="r" state="O"/>
    <connection from="-265" to="267" fromLane="1" toLane="1" via=":114_9_0" tl="114" linkIndex="9" dir="s" state="O"/>
    <connection from="-265" to="267" fromLane="2" toLane="2" via=":114_9_1" tl="114" linkIndex="10" dir="s" state="O"/>
    <connection from="-265" to="-115" fromLane="2" toLane="2" via=":114_11_0" tl="114" linkIndex="11" dir="l" state="o"/>
    <connection from="-267" to="-115" fromLane="1" toLane="1" via=":114_0_0" tl="114" linkIndex="0" dir="r" state="O"/>
    <connection from="-267" to="265" fromLane="1" toLane="1" via=":114_1_0" tl="114" linkIndex="1" dir="s" state="O"/>
    <connection from="-267" to="265" fromLane="2" toLane="2" via=":114_1_1" tl="114" linkIndex="2" dir="s" state="O"/>
    <connection from="-267" to="281" fromLane="2" toLane="2" via=":114_3_0" tl="114" linkIndex="3" dir="l" state="o"/>
    <connection from="-281" to="267" fromLane="1" toLane="1" via=":114_4_0" tl="114" linkIndex="4" dir="r" state="o"/>
    <connection from="-281" to="-115" fromLane="1" toLane="1" via=":114_5_0" tl="114" linkIndex="5" dir="s" state="o"/>
    <connection from="-281" to="-115" fromLane="2" toLane="2" via=":114_5_1" tl="114" linkIndex="6" dir="s" state="o"/>
    <connection from="-281" to="265" fromLane="2" toLane="2" via=":114_7_0" tl="114" linkIndex="7" dir="l" state="o"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="O"/>
    <connection from="-3" to="17" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="O"/>
    <connection from="-3" to="17" fromLane="2" toLane="2" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="O"/>
    <connection from="-3" to="11" fromLane="2" toLane="2" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-38" to="80" fromLane="1" toLane="1" via=":4_30_0" tl="4" linkIndex="30" dir="r" state="o"/>
    <connection from="-38" to="22" fromLane="1" toLane="1" via=":4_31_0" tl="4" linkIndex="31" dir="R" state="o"/>
    <connection from="-38" to="102" fromLane="1" toLane="2" via=":4_32_0" tl="4" linkIndex="32" dir="R" state="o"/>
    <connection from="-38" to="-5" fromLane="1" toLane="1" via=":4_33_0" tl="4" linkIndex="33" dir="s" state="o"/>
    <connection from="-38" to="-5" fromLane="2" toLane="2" via=":4_33_1" tl="4" linkIndex="34" dir="s" state="o"/>
    <connection from="-38" to="24" fromLane="2" toLane="2" via=":4_35_0" tl="4" linkIndex="35" dir="l" state="o"/>
    <connection from="-395" to="-234" fromLane="1" toLane="1" via=":226_4_0" tl="226" linkIndex="4" dir="r" state="o"/>
    <connection from="-395" to="-227" fromLane="1" toLane="1" via=":226_5_0" tl="226" linkIndex="5" dir="L" state="o"/>
    <connection from="-395" to="-227" fromLane="2" toLane="2" via=":226_5_1" tl="226" linkIndex="6" dir="L" state="o"/>
    <connection from="-395" to="413" fromLane="2" toLane="2" via=":226_7_0" tl="226" linkIndex="7" dir="l" state="o"/>
    <connection from="-413" to="395" fromLane="1" toLane="1" via=":226_8_0" tl="226" linkIndex="8" dir="r" state="O"/>
    <connection from="-413" to="-234" fromLane="1" toLane="1" via=":226_9_0" tl="226" linkIndex="9" dir="s" state="o"/>
    <connection from="-413" to="-234" fromLane="2" toLane="2" via=":226_9_1" tl="226" linkIndex="10" dir="s" state="o"/>
    <connection from="-413" to="-227" fromLane="2" toLane="2" via=":226_11_0" tl="226" linkIndex="11" dir="l" state="o"/>
    <connection from="-5" to="17" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="r" state="o"/>
    <connection from="-5" to="11" fromLane="2" toLane="2" via=":1_13_0" tl="1" linkIndex="13" dir="L" state="o"/>
    <connection from="-5" to="3" fromLane="2" toLane="2" via=":1_14_0" tl="1" linkIndex="14" dir="l" state="o"/>
    <connection from="-516" to="-248" fromLane="1" toLane="1" via=":247_3_0" tl="247" linkIndex="3" dir="r" state="o"/>
    <connection from="-516" to="-248" fromLane="2" toLane="2" via=":247_3_1" tl="247" linkIndex="4" dir="r" state="o"/>
    <connection from="-516" to="524" fromLane="2" toLane="2" via=":247_5_0" tl="247" linkIndex="5" dir="l" state="o"/>
    <connection from="-524" to="516" fromLane="1" toLane="1" via=":247_6_0" tl="247" linkIndex="6" dir="r" state="O"/>
    <connection from="-524" to="-248" fromLane="1" toLane="1" via=":247_7_0" tl="247" linkIndex="7" dir="s" state="O"/>
    <connection from="-524" to="-248" fromLane="2" toLane="2" via=":247_7_1" tl="247" linkIndex="8" dir="s" state="O"/>
    <connection from="-525" to="529" fromLane="1" toLane="1" via=":254_10_0" tl="254" linkIndex="10" dir="r" state="o"/>
    <connection from="-525" to="541" fromLane="1" toLane="1" via=":254_11_0" tl="254" linkIndex="11" dir="R" state="o"/>
    <connection from="-525" to="531" fromLane="1" toLane="1" via=":254_12_0" tl="254" linkIndex="12" dir="s" state="o"/>
    <connection from="-525" to="531" fromLane="2" toLane="2" via=":254_12_1" tl="254" linkIndex="13" dir="s" state="o"/>
    <connection from="-525" to="-255" fromLane="2" toLane="2" via=":254_14_0" tl="254" linkIndex="14" dir="l" state="o"/>
    <connection from="-529" to="541" fromLane="1" toLane="1" via=":254_5_0" tl="254" linkIndex="5" dir="r" state="O"/>
    <connection from="-529" to="531" fromLane="1" toLane="1" via=":254_6_0" tl="254" linkIndex="6" dir="s" state="O"/>
    <connection from="-529" to="531" fromLane="2" toLane="2" via=":254_6_1" tl="254" linkIndex="7" dir="s" state="O"/>
    <connection from="-529" to="-255" fromLane="2" toLane="2" via=":254_8_0" tl="254" linkIndex="8" dir="L" state="o"/>
    <connection from="-529" to="525" fromLane="2" toLane="2" via=":254_9_0" tl="254" linkIndex="9" dir="l" state="o"/>
    <connection from="-531" to="-255" fromLane="1" toLane="1" via=":254_20_0" tl="254" linkIndex="20" dir="r" state="O"/>
    <connection from="-531" to="525" fromLane="1" toLane="1" via=":254_21_0" tl="254" linkIndex="21" dir="R" state="O"/>
    <connection from="-531" to="529" fromLane="1" toLane="1" via=":254_22_0" tl="254" linkIndex="22" dir="s" state="O"/>
    <connection from="-531" to="529" fromLane="2" toLane="2" via=":254_22_1" tl="254" linkIndex="23" dir="s" state="O"/>
    <connection from="-531" to="541" fromLane="2" toLane="2" via=":254_24_0" tl="254" linkIndex="24" dir="l" state="o"/>
    <connection from="-541" to="531" fromLane="1" toLane="1" via=":254_0_0" tl="254" linkIndex="0" dir="r" state="o"/>
    <connection from="-541" to="-255" fromLane="1" toLane="1" via=":254_1_0" tl="254" linkIndex="1" dir="s" state="o"/>
    <connection from="-541" to="-255" fromLane="2" toLane="2" via=":254_1_1" tl="254" linkIndex="2" dir="s" state="o"/>
    <connection from="-541" to="525" fromLane="2" toLane="2" via=":254_3_0" tl="254" linkIndex="3" dir="L" state="o"/>
    <connection from="-541" to="529" fromLane="2" toLane="2" via=":254_4_0" tl="254" linkIndex="4" dir="l" state="o"/>
    <connection from="-553" to="-525" fromLane="1" toLane="1" via=":256_4_0" tl="256" linkIndex="4" dir="r" state="o"/>
    <connection from="-553" to="-257" fromLane="1" toLane="1" via=":256_5_0" tl="256" linkIndex="5" dir="s" state="o"/>
    <connection from="-553" to="-257" fromLane="2" toLane="2" via=":256_5_1" tl="256" linkIndex="6" dir="s" state="o"/>
    <connection from="-553" to="565" fromLane="2" toLane="2" via=":256_7_0" tl="256" linkIndex="7" dir="l" state="o"/>
    <connection from="-565" to="553" fromLane="1" toLane="1" via=":256_8_0" tl="256" linkIndex="8" dir="r" state="O"/>
    <connection from="-565" to="-525" fromLane="1" toLane="1" via=":256_9_0" tl="256" linkIndex="9" dir="s" state="O"/>
    <connection from="-565" to="-525" fromLane="2" toLane="2" via=":256_9_1" tl="256" linkIndex="10" dir="s" state="O"/>
    <connection from="-565" to="-257" fromLane="2" toLane="2" via=":256_11_0" tl="256" linkIndex="11" dir="l" state="o"/>
    <connection from="-571" to="575" fromLane="1" toLane="1" via=":260_0_0" tl="260" linkIndex="0" dir="r" state="O"/>
    <connection from="-571" to="-261" fromLane="1" toLane="1" via=":260_1_0" tl="260" linkIndex="1" dir="s" state="O"/>
    <connection from="-571" to="-261" fromLane="2" toLane="2" via=":260_1_1" tl="260" linkIndex="2" dir="s" state="O"/>
    <connection from="-571" to="573" fromLane="2" toLane="2" via=":260_3_0" tl="260" linkIndex="3" dir="l" state="o"/>
    <connection from="-573" to="571" fromLane="1" toLane="1" via=":260_4_0" tl="260" linkIndex="4" dir="r" state="o"/>
    <connection from="-573" to="575" fromLane="1" toLane="2" via=":260_5_0" tl="260" linkIndex="5" dir="R" state="o"/>
    <connection from="-573" to="-261" fromLane="2" toLane="2" via=":260_6_0" tl="260" linkIndex="6" dir="l" state="o"/>
    <connection from="-575" to="-261" fromLane="1" toLane="1" via=":260_11_0" tl="260" linkIndex="11" dir="r" state="o"/>
    <connection from="-575" to="573" fromLane="2" toLane="2" via=":260_12_0" tl="260" linkIndex="12" dir="L" state="o"/>
    <connection from="-575" to="571" fromLane="2" toLane="2" via=":260_13_0" tl="260" linkIndex="13" dir="l" state="o"/>
    <connection from="-577" to="583" fromLane="1" toLane="1" via=":266_0_0" tl="266" linkIndex="0" dir="r" state="O"/>
    <connection from="-577" to="-267" fromLane="1" toLane="1" via=":266_1_0" tl="266" linkIndex="1" dir="R" state="O"/>
    <connection from="-577" to="-267" fromLane="2" toLane="2" via=":266_1_1" tl="266" linkIndex="2" dir="R" state="O"/>
    <connection from="-583" to="-267" fromLane="1" toLane="1" via=":266_6_0" tl="266" linkIndex="6" dir="r" state="o"/>
    <connection from="-583" to="-267" fromLane="2" toLane="2" via=":266_6_1" tl="266" linkIndex="7" dir="r" state="o"/>
    <connection from="-583" to="577" fromLane="2" toLane="2" via=":266_8_0" tl="266" linkIndex="8" dir="l" state="o"/>
    <connection from="-587" to="-281" fromLane="1" toLane="1" via=":280_3_0" tl="280" linkIndex="3" dir="s" state="O"/>
    <connection from="-587" to="-281" fromLane="2" toLane="2" via=":280_3_1" tl="280" linkIndex="4" dir="s" state="O"/>
    <connection from="-587" to="593" fromLane="2" toLane="2" via=":280_5_0" tl="280" linkIndex="5" dir="l" state="o"/>
    <connection from="-593" to="587" fromLane="1" toLane="1" via=":280_6_0" tl="280" linkIndex="6" dir="r" state="o"/>
    <connection from="-593" to="587" fromLane="2" toLane="2" via=":280_6_1" tl="280" linkIndex="7" dir="r" state="o"/>
    <connection from="-593" to="-281" fromLane="2" toLane="2" via=":280_8_0" tl="280" linkIndex="8" dir="l" state="o"/>
    <connection from="-595" to="601" fromLane="1" toLane="1" via=":224_0_0" tl="224" linkIndex="0" dir="r" state="O"/>
    <connection from="-595" to="597" fromLane="1" toLane="1" via=":224_1_0" tl="224" linkIndex="1" dir="s" state="O"/>
    <connection from="-595" to="597" fromLane="2" toLane="2" via=":224_1_1" tl="224" linkIndex="2" dir="s" state="O"/>
    <connection from="-595" to="-225" fromLane="2" toLane="2" via=":224_3_0" tl="224" linkIndex="3" dir="l" state="o"/>
    <connection from="-597" to="-225" fromLane="1" toLane="1" via=":224_7_0" tl="224" linkIndex="7" dir="r" state="O"/>
    <connection from="-597" to="595" fromLane="1" toLane="1" via=":224_8_0" tl="224" linkIndex="8" dir="s" state="O"/>
    <connection from="-597" to="595" fromLane="2" toLane="2" via=":224_8_1" tl="224" linkIndex="9" dir="s" state="O"/>
    <connection from="-597" to="601" fromLane="2" toLane="2" via=":224_10_0" tl="224" linkIndex="10" dir="l" state="o"/>
    <connection from="-601" to="597" fromLane="1" toLane="1" via=":224_11_0" tl="224" linkIndex="11" dir="r" state="o"/>
    <connection from="-601" to="-225" fromLane="1" toLane="1" via=":224_12_0" tl="224" linkIndex="12" dir="R" state="o"/>
    <connection from="-601" to="-225" fromLane="2" toLane="2" via=":224_12_1" tl="224" linkIndex="13" dir="R" state="o"/>
    <connection from="-601" to="595" fromLane="2" toLane="2" via=":224_14_0" tl="224" linkIndex="14" dir="l" state="o"/>
    <connection from="-80" to="22" fromLane="1" toLane="1" via=":4_24_0" tl="4" linkIndex="24" dir="r" state="o"/>
    <connection from="-80" to="102" fromLane="1" toLane="1" via=":4_25_0" tl="4" linkIndex="25" dir="R" state="o"/>
    <connection from="-80" to="-5" fromLane="1" toLane="1" via=":4_26_0" tl="4" linkIndex="26" dir="s" state="o"/>
    <connection from="-80" to="-5" fromLane="2" toLane="2" via=":4_26_1" tl="4" linkIndex="27" dir="s" state="o"/>
    <connection from="-80" to="24" fromLane="2" toLane="2" via=":4_28_0" tl="4" linkIndex="28" dir="L" state="o"/>
    <connection from="-80" to="38" fromLane="2" toLane="2" via=":4_29_0" tl="4" linkIndex="29" dir="l" state="o"/>
    <connection from="102" to="234" fromLane="1" toLane="1" via=":101_12_0" tl="101" linkIndex="12" dir="r" state="o"/>
    <connection from="102" to="248" fromLane="1" toLane="1" via=":101_13_0" tl="101" linkIndex="13" dir="s" state="o"/>
    <connection from="102" to="248" fromLane="2" toLane="2" via=":101_13_1" tl="101" linkIndex="14" dir="s" state="o"/>
    <connection from="102" to="-109" fromLane="2" toLane="2" via=":101_15_0" tl="101" linkIndex="15" dir="l" state="o"/>
    <connection from="104" to="257" fromLane="1" toLane="1" via=":103_8_0" tl="103" linkIndex="8" dir="r" state="O"/>
    <connection from="104" to="255" fromLane="1" toLane="1" via=":103_9_0" tl="103" linkIndex="9" dir="R" state="o"/>
    <connection from="104" to="255" fromLane="2" toLane="2" via=":103_9_1" tl="103" linkIndex="10" dir="R" state="o"/>
    <connection from="104" to="249" fromLane="2" toLane="2" via=":103_11_0" tl="103" linkIndex="11" dir="l" state="o"/>
    <connection from="108" to="-249" fromLane="1" toLane="1" via=":107_8_0" tl="107" linkIndex="8" dir="r" state="O"/>
    <connection from="108" to="261" fromLane="1" toLane="1" via=":107_9_0" tl="107" linkIndex="9" dir="s" state="O"/>
    <connection from="108" to="261" fromLane="2" toLane="2" via=":107_9_1" tl="107" linkIndex="10" dir="s" state="O"/>
    <connection from="108" to="-117" fromLane="2" toLane="2" via=":107_11_0" tl="107" linkIndex="11" dir="l" state="o"/>
    <connection from="109" to="-102" fromLane="1" toLane="1" via=":101_0_0" tl="101" linkIndex="0" dir="r" state="O"/>
    <connection from="109" to="234" fromLane="1" toLane="1" via=":101_1_0" tl="101" linkIndex="1" dir="s" state="O"/>
    <connection from="109" to="234" fromLane="2" toLane="2" via=":101_1_1" tl="101" linkIndex="2" dir="s" state="O"/>
    <connection from="109" to="248" fromLane="2" toLane="2" via=":101_3_0" tl="101" linkIndex="3" dir="l" state="o"/>
    <connection from="11" to="104" fromLane="1" toLane="1" via=":10_3_0" tl="10" linkIndex="3" dir="s" state="O"/>
    <connection from="11" to="104" fromLane="2" toLane="2" via=":10_3_1" tl="10" linkIndex="4" dir="s" state="O"/>
    <connection from="11" to="108" fromLane="2" toLane="2" via=":10_5_0" tl="10" linkIndex="5" dir="l" state="o"/>
    <connection from="115" to="265" fromLane="1" toLane="1" via=":114_12_0" tl="114" linkIndex="12" dir="r" state="o"/>
    <connection from="115" to="281" fromLane="1" toLane="1" via=":114_13_0" tl="114" linkIndex="13" dir="s" state="o"/>
    <connection from="115" to="281" fromLane="2" toLane="2" via=":114_13_1" tl="114" linkIndex="14" dir="s" state="o"/>
    <connection from="115" to="267" fromLane="2" toLane="2" via=":114_15_0" tl="114" linkIndex="15" dir="l" state="o"/>
    <connection from="116" to="220" fromLane="1" toLane="1" via=":23_0_0" tl="23" linkIndex="0" dir="L" state="O"/>
    <connection from="116" to="220" fromLane="2" toLane="2" via=":23_0_1" tl="23" linkIndex="1" dir="L" state="O"/>
    <connection from="116" to="-24" fromLane="2" toLane="2" via=":23_2_0" tl="23" linkIndex="2" dir="l" state="o"/>
    <connection from="117" to="-108" fromLane="1" toLane="1" via=":107_12_0" tl="107" linkIndex="12" dir="r" state="o"/>
    <connection from="117" to="-249" fromLane="1" toLane="2" via=":107_13_0" tl="107" linkIndex="13" dir="R" state="o"/>
    <connection from="117" to="261" fromLane="1" toLane="1" via=":107_14_0" tl="107" linkIndex="14" dir="s" state="o"/>
    <connection from="117" to="261" fromLane="2" toLane="2" via=":107_14_1" tl="107" linkIndex="15" dir="s" state="o"/>
    <connection from="17" to="109" fromLane="1" toLane="1" via=":16_6_0" tl="16" linkIndex="6" dir="r" state="O"/>
    <connection from="17" to="115" fromLane="1" toLane="1" via=":16_7_0" tl="16" linkIndex="7" dir="s" state="O"/>
    <connection from="17" to="115" fromLane="2" toLane="2" via=":16_7_1" tl="16" linkIndex="8" dir="s" state="O"/>
    <connection from="220" to="225" fromLane="1" toLane="1" via=":37_0_0" tl="37" linkIndex="0" dir="r" state="o"/>
    <connection from="220" to="221" fromLane="1" toLane="1" via=":37_1_0" tl="37" linkIndex="1" dir="s" state="o"/>
    <connection from="220" to="221" fromLane="2" toLane="2" via=":37_1_1" tl="37" linkIndex="2" dir="s" state="o"/>
    <connection from="220" to="-38" fromLane="2" toLane="2" via=":37_3_0" tl="37" linkIndex="3" dir="l" state="o"/>
    <connection from="221" to="233" fromLane="1" toLane="1" via=":79_0_0" tl="79" linkIndex="0" dir="r" state="o"/>
    <connection from="221" to="227" fromLane="1" toLane="1" via=":79_1_0" tl="79" linkIndex="1" dir="L" state="o"/>
    <connection from="221" to="227" fromLane="2" toLane="2" via=":79_1_1" tl="79" linkIndex="2" dir="L" state="o"/>
    <connection from="221" to="-80" fromLane="2" toLane="2" via=":79_3_0" tl="79" linkIndex="3" dir="l" state="o"/>
    <connection from="225" to="595" fromLane="1" toLane="1" via=":224_4_0" tl="224" linkIndex="4" dir="r" state="o"/>
    <connection from="225" to="601" fromLane="2" toLane="2" via=":224_5_0" tl="224" linkIndex="5" dir="L" state="o"/>
    <connection from="225" to="597" fromLane="2" toLane="2" via=":224_6_0" tl="224" linkIndex="6" dir="l" state="o"/>
    <connection from="227" to="413" fromLane="1" toLane="1" via=":226_12_0" tl="226" linkIndex="12" dir="r" state="O"/>
    <connection from="227" to="395" fromLane="1" toLane="2" via=":226_13_0" tl="226" linkIndex="13" dir="R" state="O"/>
    <connection from="227" to="-234" fromLane="1" toLane="1" via=":226_14_0" tl="226" linkIndex="14" dir="s" state="O"/>
    <connection from="227" to="-234" fromLane="2" toLane="2" via=":226_14_1" tl="226" linkIndex="15" dir="s" state="O"/>
    <connection from="234" to="-227" fromLane="1" toLane="1" via=":226_0_0" tl="226" linkIndex="0" dir="s" state="O"/>
    <connection from="234" to="-227" fromLane="2" toLane="2" via=":226_0_1" tl="226" linkIndex="1" dir="s" state="O"/>
    <connection from="234" to="413" fromLane="2" toLane="2" via=":226_2_0" tl="226" linkIndex="2" dir="L" state="o"/>
    <connection from="234" to="395" fromLane="2" toLane="2" via=":226_3_0" tl="226" linkIndex="3" dir="l" state="o"/>
    <connection from="24" to="-116" fromLane="1" toLane="1" via=":23_3_0" tl="23" linkIndex="3" dir="r" state="o"/>
    <connection from="24" to="220" fromLane="2" toLane="2" via=":23_4_0" tl="23" linkIndex="4" dir="l" state="o"/>
    <connection from="248" to="524" fromLane="1" toLane="1" via=":247_0_0" tl="247" linkIndex="0" dir="s" state="O"/>
    <connection from="248" to="524" fromLane="2" toLane="2" via=":247_0_1" tl="247" linkIndex="1" dir="s" state="O"/>
    <connection from="248" to="516" fromLane="2" toLane="2" via=":247_2_0" tl="247" linkIndex="2" dir="l" state="o"/>
    <connection from="249" to="261" fromLane="1" toLane="1" via=":107_4_0" tl="107" linkIndex="4" dir="r" state="o"/>
    <connection from="249" to="-117" fromLane="1" toLane="1" via=":107_5_0" tl="107" linkIndex="5" dir="L" state="o"/>
    <connection from="249" to="-117" fromLane="2" toLane="2" via=":107_5_1" tl="107" linkIndex="6" dir="L" state="o"/>
    <connection from="249" to="-108" fromLane="2" toLane="2" via=":107_7_0" tl="107" linkIndex="7" dir="l" state="o"/>
    <connection from="255" to="525" fromLane="1" toLane="1" via=":254_15_0" tl="254" linkIndex="15" dir="r" state="o"/>
    <connection from="255" to="529" fromLane="1" toLane="1" via=":254_16_0" tl="254" linkIndex="16" dir="R" state="o"/>
    <connection from="255" to="541" fromLane="1" toLane="1" via=":254_17_0" tl="254" linkIndex="17" dir="s" state="o"/>
    <connection from="255" to="541" fromLane="2" toLane="2" via=":254_17_1" tl="254" linkIndex="18" dir="s" state="o"/>
    <connection from="255" to="531" fromLane="2" toLane="2" via=":254_19_0" tl="254" linkIndex="19" dir="l" state="o"/>
    <connection from="257" to="565" fromLane="1" toLane="1" via=":256_12_0" tl="256" linkIndex="12" dir="r" state="o"/>
    <connection from="257" to="553" fromLane="1" toLane="1" via=":256_13_0" tl="256" linkIndex="13" dir="s" state="o"/>
    <connection from="257" to="553" fromLane="2" toLane="2" via=":256_13_1" tl="256" linkIndex="14" dir="s" state="o"/>
    <connection from="257" to="-525" fromLane="2" toLane="2" via=":256_15_0" tl="256" linkIndex="15" dir="l" state="o"/>
    <connection from="261" to="573" fromLane="1" toLane="1" via=":260_7_0" tl="260" linkIndex="7" dir="r" state="O"/>
    <connection from="261" to="571" fromLane="1" toLane="1" via=":260_8_0" tl="260" linkIndex="8" dir="s" state="O"/>
    <connection from="261" to="571" fromLane="2" toLane="2" via=":260_8_1" tl="260" linkIndex="9" dir="s" state="O"/>
    <connection from="261" to="575" fromLane="2" toLane="2" via=":260_10_0" tl="260" linkIndex="10" dir="l" state="o"/>
    <connection from="265" to="-516" fromLane="1" toLane="1" via=":264_0_0" dir="r" state="M"/>
    <connection from="265" to="-516" fromLane="2" toLane="2" via=":264_0_1" dir="r" state="M"/>
    <connection from="267" to="577" fromLane="1" toLane="1" via=":266_3_0" tl="266" linkIndex="3" dir="L" state="O"/>
    <connection from="267" to="577" fromLane="2" toLane="2" via=":266_3_1" tl="266" linkIndex="4" dir="L" state="O"/>
    <connection from="267" to="583" fromLane="2" toLane="2" via=":266_5_0" tl="266" linkIndex="5" dir="l" state="o"/>
    <connection from="281" to="593" fromLane="1" toLane="1" via=":280_0_0" tl="280" linkIndex="0" dir="r" state="O"/>
    <connection from="281" to="587" fromLane="1" toLane="1" via=":280_1_0" tl="280" linkIndex="1" dir="s" state="O"/>
    <connection from="281" to="587" fromLane="2" toLane="2" via=":280_1_1" tl="280" linkIndex="2" dir="s" state="O"/>
    <connection from="3" to="117" fromLane="1" toLane="1" via=":2_3_0" tl="2" linkIndex="3" dir="s" state="O"/>
    <connection from="3" to="117" fromLane="2" toLane="2" via=":2_3_1" tl="2" linkIndex="4" dir="s" state="O"/>
    <connection from="3" to="116" fromLane="2" toLane="2" via=":2_5_0" tl="2" linkIndex="5" dir="l" state="o"/>
    <connection from="38" to="-220" fromLane="1" toLane="1" via=":37_4_0" tl="37" linkIndex="4" dir="r" state="O"/>
    <connection from="38" to="225" fromLane="1" toLane="1" via=":37_5_0" tl="37" linkIndex="5" dir="s" state="O"/>
    <connection from="38" to="225" fromLane="2" toLane="2" via=":37_5_1" tl="37" linkIndex="6" dir="s" state="O"/>
    <connection from="38" to="221" fromLane="2" toLane="2" via=":37_7_0" tl="37" linkIndex="7" dir="l" state="o"/>
    <connection from="5" to="24" fromLane="1" toLane="1" via=":4_6_0" tl="4" linkIndex="6" dir="r" state="o"/>
    <connection from="5" to="38" fromLane="1" toLane="1" via=":4_7_0" tl="4" linkIndex="7" dir="s" state="o"/>
    <connection from="5" to="38" fromLane="2" toLane="2" via=":4_7_1" tl="4" linkIndex="8" dir="s" state="o"/>
    <connection from="5" to="80" fromLane="2" toLane="2" via=":4_9_0" tl="4" linkIndex="9" dir="L" state="o"/>
    <connection from="5" to="22" fromLane="2" toLane="2" via=":4_10_0" tl="4" linkIndex="10" dir="L" state="o"/>
    <connection from="5" to="102" fromLane="2" toLane="2" via=":4_11_0" tl="4" linkIndex="11" dir="l" state="o"/>
    <connection from="516" to="-265" fromLane="1" toLane="1" via=":264_2_0" dir="l" state="M"/>
    <connection from="516" to="-265" fromLane="2" toLane="2" via=":264_2_1" dir="l" state="M"/>
    <connection from="525" to="-257" fromLane="1" toLane="1" via=":256_0_0" tl="256" linkIndex="0" dir="r" state="O"/>
    <connection from="525" to="565" fromLane="1" toLane="1" via=":256_1_0" tl="256" linkIndex="1" dir="s" state="O"/>
    <connection from="525" to="565" fromLane="2" toLane="2" via=":256_1_1" tl="256" linkIndex="2" dir="s" state="O"/>
    <connection from="525" to="553" fromLane="2" toLane="2" via=":256_3_0" tl="256" linkIndex="3" dir="l" state="o"/>
    <connection from="553" to="-577" fromLane="1" toLane="1" via=":552_2_0" dir="s" state="M"/>
    <connection from="553" to="-577" fromLane="2" toLane="2" via=":552_2_1" dir="s" state="M"/>
    <connection from="577" to="-553" fromLane="1" toLane="1" via=":552_0_0" dir="s" state="M"/>
    <connection from="577" to="-553" fromLane="2" toLane="2" via=":552_0_1" dir="s" state="M"/>
    <connection from="80" to="-221" fromLane="1" toLane="1" via=":79_4_0" tl="79" linkIndex="4" dir="r" state="O"/>
    <connection from="80" to="233" fromLane="1" toLane="1" via=":79_5_0" tl="79" linkIndex="5" dir="s" state="O"/>
    <connection from="80" to="233" fromLane="2" toLane="2" via=":79_5_1" tl="79" linkIndex="6" dir="s" state="O"/>
    <connection from="80" to="227" fromLane="2" toLane="2" via=":79_7_0" tl="79" linkIndex="7" dir="l" state="o"/>

    <connection from=":1_0" to="5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_1" to="17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_1" to="17" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_3" to="11" fromLane="0" toLane="2" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="11" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_5" to="5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":1_5" to="5" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":1_7" to="17" fromLane="0" toLane="2" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="17" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1_8" to="11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_9" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_9" to="3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_11" to="5" fromLane="0" toLane="2" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1_12" to="17" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_13" to="11" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":1_14" to="3" fromLane="0" toLane="2" via=":1_18_0" dir="l" state="m"/>
    <connection from=":1_18" to="3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":10_0" to="108" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":10_1" to="-11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_1" to="-11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":10_3" to="104" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_3" to="104" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":10_5" to="108" fromLane="0" toLane="2" via=":10_9_0" dir="l" state="m"/>
    <connection from=":10_9" to="108" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":10_6" to="-11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":10_6" to="-11" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":10_8" to="104" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":101_0" to="-102" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":101_1" to="234" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":101_1" to="234" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":101_3" to="248" fromLane="0" toLane="2" via=":101_16_0" dir="l" state="m"/>
    <connection from=":101_16" to="248" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":101_4" to="-109" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":101_5" to="-102" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":101_5" to="-102" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":101_7" to="234" fromLane="0" toLane="2" via=":101_17_0" dir="l" state="m"/>
    <connection from=":101_17" to="234" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":101_8" to="248" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":101_9" to="-109" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":101_9" to="-109" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":101_11" to="-102" fromLane="0" toLane="2" via=":101_18_0" dir="l" state="m"/>
    <connection from=":101_18" to="-102" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":101_12" to="234" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":101_13" to="248" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":101_13" to="248" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":101_15" to="-109" fromLane="0" toLane="2" via=":101_19_0" dir="l" state="m"/>
    <connection from=":101_19" to="-109" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":103_0" to="249" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":103_0" to="249" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":103_2" to="-104" fromLane="0" toLane="2" via=":103_16_0" dir="L" state="m"/>
    <connection from=":103_16" to="-104" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":103_3" to="257" fromLane="0" toLane="2" via=":103_17_0" dir="l" state="m"/>
    <connection from=":103_17" to="257" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":103_4" to="255" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":103_5" to="249" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":103_5" to="249" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":103_7" to="-104" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":103_8" to="257" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":103_9" to="255" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":103_9" to="255" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":103_11" to="249" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":103_12" to="-104" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":103_13" to="257" fromLane="0" toLane="2" dir="R" state="M"/>
    <connection from=":103_14" to="255" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":103_14" to="255" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":107_0" to="-117" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":107_1" to="-108" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":107_1" to="-108" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":107_3" to="-249" fromLane="0" toLane="2" via=":107_16_0" dir="l" state="m"/>
    <connection from=":107_16" to="-249" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":107_4" to="261" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":107_5" to="-117" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":107_5" to="-117" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":107_7" to="-108" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":107_8" to="-249" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":107_9" to="261" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":107_9" to="261" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":107_11" to="-117" fromLane="0" toLane="2" via=":107_17_0" dir="l" state="m"/>
    <connection from=":107_17" to="-117" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":107_12" to="-108" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":107_13" to="-249" fromLane="0" toLane="2" dir="R" state="M"/>
    <connection from=":107_14" to="261" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":107_14" to="261" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":114_0" to="-115" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":114_1" to="265" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":114_1" to="265" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":114_3" to="281" fromLane="0" toLane="2" via=":114_16_0" dir="l" state="m"/>
    <connection from=":114_16" to="281" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":114_4" to="267" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":114_5" to="-115" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":114_5" to="-115" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":114_7" to="265" fromLane="0" toLane="2" via=":114_17_0" dir="l" state="m"/>
    <connection from=":114_17" to="265" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":114_8" to="281" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":114_9" to="267" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":114_9" to="267" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":114_11" to="-115" fromLane="0" toLane="2" via=":114_18_0" dir="l" state="m"/>
    <connection from=":114_18" to="-115" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":114_12" to="265" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":114_13" to="281" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":114_13" to="281" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":114_15" to="267" fromLane="0" toLane="2" via=":114_19_0" dir="l" state="m"/>
    <connection from=":114_19" to="267" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":16_0" to="-17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_0" to="-17" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":16_2" to="109" fromLane="0" toLane="2" via=":16_9_0" dir="l" state="m"/>
    <connection from=":16_9" to="109" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":16_3" to="115" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_3" to="115" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":16_5" to="-17" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":16_6" to="109" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_7" to="115" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_7" to="115" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_0" to="116" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_1" to="-3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_1" to="-3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_3" to="117" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_3" to="117" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":2_5" to="116" fromLane="0" toLane="2" via=":2_9_0" dir="l" state="m"/>
    <connection from=":2_9" to="116" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":2_6" to="-3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_6" to="-3" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":2_8" to="117" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":224_0" to="601" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":224_1" to="597" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":224_1" to="597" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":224_3" to="-225" fromLane="0" toLane="2" via=":224_15_0" dir="l" state="m"/>
    <connection from=":224_15" to="-225" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":224_4" to="595" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":224_5" to="601" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":224_6" to="597" fromLane="0" toLane="2" via=":224_16_0" dir="l" state="m"/>
    <connection from=":224_16" to="597" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":224_7" to="-225" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":224_8" to="595" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":224_8" to="595" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":224_10" to="601" fromLane="0" toLane="2" via=":224_17_0" dir="l" state="m"/>
    <connection from=":224_17" to="601" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":224_11" to="597" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":224_12" to="-225" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":224_12" to="-225" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":224_14" to="595" fromLane="0" toLane="2" via=":224_18_0" dir="l" state="m"/>
    <connection from=":224_18" to="595" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":226_0" to="-227" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":226_0" to="-227" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":226_2" to="413" fromLane="0" toLane="2" via=":226_16_0" dir="L" state="m"/>
    <connection from=":226_16" to="413" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":226_3" to="395" fromLane="0" toLane="2" via=":226_17_0" dir="l" state="m"/>
    <connection from=":226_17" to="395" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":226_4" to="-234" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":226_5" to="-227" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":226_5" to="-227" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":226_7" to="413" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":226_8" to="395" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":226_9" to="-234" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":226_9" to="-234" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":226_11" to="-227" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":226_12" to="413" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":226_13" to="395" fromLane="0" toLane="2" dir="R" state="M"/>
    <connection from=":226_14" to="-234" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":226_14" to="-234" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":23_0" to="220" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":23_0" to="220" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":23_2" to="-24" fromLane="0" toLane="2" via=":23_8_0" dir="l" state="m"/>
    <connection from=":23_8" to="-24" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":23_3" to="-116" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":23_4" to="220" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":23_5" to="-24" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":23_6" to="-116" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":23_6" to="-116" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":247_0" to="524" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_0" to="524" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":247_2" to="516" fromLane="0" toLane="2" via=":247_9_0" dir="l" state="m"/>
    <connection from=":247_9" to="516" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":247_3" to="-248" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":247_3" to="-248" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":247_5" to="524" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":247_6" to="516" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":247_7" to="-248" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247_7" to="-248" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":254_0" to="531" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":254_1" to="-255" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":254_1" to="-255" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":254_3" to="525" fromLane="0" toLane="2" via=":254_25_0" dir="L" state="m"/>
    <connection from=":254_25" to="525" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":254_4" to="529" fromLane="0" toLane="2" via=":254_26_0" dir="l" state="m"/>
    <connection from=":254_26" to="529" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":254_5" to="541" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":254_6" to="531" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":254_6" to="531" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":254_8" to="-255" fromLane="0" toLane="2" via=":254_27_0" dir="L" state="m"/>
    <connection from=":254_27" to="-255" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":254_9" to="525" fromLane="0" toLane="2" via=":254_28_0" dir="l" state="m"/>
    <connection from=":254_28" to="525" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":254_10" to="529" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":254_11" to="541" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":254_12" to="531" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":254_12" to="531" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":254_14" to="-255" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":254_15" to="525" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":254_16" to="529" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":254_17" to="541" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":254_17" to="541" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":254_19" to="531" fromLane="0" toLane="2" via=":254_29_0" dir="l" state="m"/>
    <connection from=":254_29" to="531" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":254_20" to="-255" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":254_21" to="525" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":254_22" to="529" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":254_22" to="529" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":254_24" to="541" fromLane="0" toLane="2" via=":254_30_0" dir="l" state="m"/>
    <connection from=":254_30" to="541" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":256_0" to="-257" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":256_1" to="565" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":256_1" to="565" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":256_3" to="553" fromLane="0" toLane="2" via=":256_16_0" dir="l" state="m"/>
    <connection from=":256_16" to="553" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":256_4" to="-525" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":256_5" to="-257" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":256_5" to="-257" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":256_7" to="565" fromLane="0" toLane="2" via=":256_17_0" dir="l" state="m"/>
    <connection from=":256_17" to="565" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":256_8" to="553" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":256_9" to="-525" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":256_9" to="-525" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":256_11" to="-257" fromLane="0" toLane="2" via=":256_18_0" dir="l" state="m"/>
    <connection from=":256_18" to="-257" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":256_12" to="565" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":256_13" to="553" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":256_13" to="553" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":256_15" to="-525" fromLane="0" toLane="2" via=":256_19_0" dir="l" state="m"/>
    <connection from=":256_19" to="-525" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":260_0" to="575" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260_1" to="-261" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260_1" to="-261" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":260_3" to="573" fromLane="0" toLane="2" via=":260_14_0" dir="l" state="m"/>
    <connection from=":260_14" to="573" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":260_4" to="571" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260_5" to="575" fromLane="0" toLane="2" dir="R" state="M"/>
    <connection from=":260_6" to="-261" fromLane="0" toLane="2" via=":260_15_0" dir="l" state="m"/>
    <connection from=":260_15" to="-261" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":260_7" to="573" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260_8" to="571" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260_8" to="571" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":260_10" to="575" fromLane="0" toLane="2" via=":260_16_0" dir="l" state="m"/>
    <connection from=":260_16" to="575" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":260_11" to="-261" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260_12" to="573" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":260_13" to="571" fromLane="0" toLane="2" via=":260_17_0" dir="l" state="m"/>
    <connection from=":260_17" to="571" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":264_0" to="-516" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":264_0" to="-516" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":264_2" to="-265" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":264_2" to="-265" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":266_0" to="583" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":266_1" to="-267" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":266_1" to="-267" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":266_3" to="577" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":266_3" to="577" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":266_5" to="583" fromLane="0" toLane="2" via=":266_9_0" dir="l" state="m"/>
    <connection from=":266_9" to="583" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":266_6" to="-267" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":266_6" to="-267" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":266_8" to="577" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":280_0" to="593" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":280_1" to="587" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":280_1" to="587" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":280_3" to="-281" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":280_3" to="-281" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":280_5" to="593" fromLane="0" toLane="2" via=":280_9_0" dir="l" state="m"/>
    <connection from=":280_9" to="593" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":280_6" to="587" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":280_6" to="587" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":280_8" to="-281" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":37_0" to="225" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":37_1" to="221" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":37_1" to="221" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":37_3" to="-38" fromLane="0" toLane="2" via=":37_16_0" dir="l" state="m"/>
    <connection from=":37_16" to="-38" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":37_4" to="-220" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":37_5" to="225" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":37_5" to="225" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":37_7" to="221" fromLane="0" toLane="2" via=":37_17_0" dir="l" state="m"/>
    <connection from=":37_17" to="221" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":37_8" to="-38" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":37_9" to="-220" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":37_9" to="-220" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":37_11" to="225" fromLane="0" toLane="2" via=":37_18_0" dir="l" state="m"/>
    <connection from=":37_18" to="225" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":37_12" to="221" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":37_13" to="-38" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":37_13" to="-38" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":37_15" to="-220" fromLane="0" toLane="2" via=":37_19_0" dir="l" state="m"/>
    <connection from=":37_19" to="-220" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":4_0" to="38" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":4_1" to="80" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":4_2" to="22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_2" to="22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_4" to="102" fromLane="0" toLane="2" via=":4_36_0" dir="L" state="m"/>
    <connection from=":4_36" to="102" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":4_5" to="-5" fromLane="0" toLane="2" via=":4_37_0" dir="l" state="m"/>
    <connection from=":4_37" to="-5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":4_6" to="24" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":4_7" to="38" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_7" to="38" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_9" to="80" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":4_10" to="22" fromLane="0" toLane="2" via=":4_38_0" dir="L" state="m"/>
    <connection from=":4_38" to="22" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":4_11" to="102" fromLane="0" toLane="2" via=":4_39_0" dir="l" state="m"/>
    <connection from=":4_39" to="102" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":4_12" to="-5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":4_13" to="24" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":4_13" to="24" fromLane="1" toLane="2" dir="R" state="M"/>
    <connection from=":4_15" to="38" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":4_16" to="80" fromLane="0" toLane="2" via=":4_40_0" dir="L" state="m"/>
    <connection from=":4_40" to="80" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":4_17" to="22" fromLane="0" toLane="2" via=":4_41_0" dir="l" state="m"/>
    <connection from=":4_41" to="22" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":4_18" to="102" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":4_19" to="-5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":4_20" to="24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_20" to="24" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_22" to="38" fromLane="0" toLane="2" via=":4_42_0" dir="L" state="m"/>
    <connection from=":4_42" to="38" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":4_23" to="80" fromLane="0" toLane="2" via=":4_43_0" dir="l" state="m"/>
    <connection from=":4_43" to="80" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":4_24" to="22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":4_25" to="102" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":4_26" to="-5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_26" to="-5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_28" to="24" fromLane="0" toLane="2" via=":4_44_0" dir="L" state="m"/>
    <connection from=":4_44" to="24" fromLane="0" toLane="2" dir="L" state="M"/>
    <connection from=":4_29" to="38" fromLane="0" toLane="2" via=":4_45_0" dir="l" state="m"/>
    <connection from=":4_45" to="38" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":4_30" to="80" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":4_31" to="22" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":4_32" to="102" fromLane="0" toLane="2" dir="R" state="M"/>
    <connection from=":4_33" to="-5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_33" to="-5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4_35" to="24" fromLane="0" toLane="2" via=":4_46_0" dir="l" state="m"/>
    <connection from=":4_46" to="24" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":552_0" to="-553" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":552_0" to="-553" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":552_2" to="-577" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":552_2" to="-577" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":79_0" to="233" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":79_1" to="227" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":79_1" to="227" fromLane="1" toLane="2" dir="L" state="M"/>
    <connection from=":79_3" to="-80" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":79_4" to="-221" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":79_5" to="233" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":79_5" to="233" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":79_7" to="227" fromLane="0" toLane="2" via=":79_16_0" dir="l" state="m"/>
    <connection from=":79_16" to="227" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":79_8" to="-80" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":79_9" to="-221" fromLane="0" toLane="2" dir="R" state="M"/>
    <connection from=":79_10" to="233" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":79_10" to="233" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":79_12" to="227" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":79_13" to="-80" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":79_13" to="-80" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":79_15" to="-221" fromLane="0" toLane="2" via=":79_17_0" dir="l" state="m"/>
    <connection from=":79_17" to="-221" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
